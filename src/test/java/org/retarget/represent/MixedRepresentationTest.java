package org.retarget.represent;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;

class MixedRepresentationTest {
    /**
     * Files whose round trip is worse than 1e-9 × height for a reason of conditioning, not of the
     * definition: iClone's CC_Base_*_UpperarmTwist01 bones are 3e-5 units long (2e-7 of the height),
     * and the torsion about such a bone amplifies the rounding of world positions.
     */
    private static final Map<String, Double> ILL_CONDITIONED = Map.of("iclone_cmu_002_01.bvh", 1e-8);

    @Test
    void positionsSurviveTheMixedRepresentationOnEveryRealFile() {
        List<String> notDefined = new ArrayList<>();
        int tested = 0;
        for (Path p : SharedBvhData.files("cmu", "other")) {
            Motion m = BvhReader.read(p).motion();
            MixedRepresentation r = MixedRepresentation.of(m, AncestorRule.SKIP_ZERO_LENGTH);
            java.util.Optional<String> problem = BoneLengths.of(m).problemOutside(r.chains());
            if (problem.isPresent()) {
                notDefined.add(p.getFileName() + ": " + problem.get());
                continue;
            }
            double[] expected = ForwardKinematics.positionsOfAllFrames(m);
            double[] actual = r.positions();
            double worst = 0;
            for (int i = 0; i < expected.length; i++) {
                worst = Math.max(worst, Math.abs(expected[i] - actual[i]));
            }
            double relative = worst / m.skeleton().height();
            double allowed = ILL_CONDITIONED.getOrDefault(p.getFileName().toString(), 1e-9);
            assertTrue(relative <= allowed, p + ": positions came back " + relative + " × height off");
            tested++;
        }
        // 99 files in cmu/ and other/; 7 of them change the lengths of bones outside R through
        // position channels (brekel, bvhtools rigify, misc walk-cycle ×2, perception neuron scene_2,
        // truebones elephant)
        assertEquals(7, notDefined.size(), "not defined on " + notDefined);
        assertEquals(92, tested);
    }

    @Test
    void anglesAreInTheirRangesAndRIsTheRootChainOnCmu() {
        Motion m = SharedBvhData.motion("cmu/01_02_25frames.bvh");
        MixedRepresentation r = MixedRepresentation.of(m, AncestorRule.SKIP_ZERO_LENGTH);
        var s = m.skeleton();
        for (int t = 0; t < r.frameCount(); t++) {
            for (int v = 0; v < s.vertexCount(); v++) {
                if (r.chains().inR(v)) {
                    assertTrue(Double.isNaN(r.zeta(t, v)));
                } else {
                    assertTrue(r.zeta(t, v) >= 0 && r.zeta(t, v) <= Math.PI);
                    assertTrue(r.omega(t, v) >= 0 && r.omega(t, v) < 2 * Math.PI);
                }
            }
        }
        List<String> inR = new ArrayList<>();
        for (int v = 0; v < s.vertexCount(); v++) {
            if (r.chains().inR(v)) {
                inR.add(s.name(v));
            }
        }
        assertEquals(List.of("Hips", "LHipJoint", "LeftUpLeg", "LeftLeg", "RHipJoint", "RightUpLeg", "RightLeg",
                "LowerBack", "Spine", "Spine1"), inR);
        // LeftHand's angle sits at the elbow: ζ at LeftForeArm between LeftArm and LeftHand
        int hand = s.indexOf("LeftHand");
        assertEquals(s.indexOf("LeftForeArm"), r.chains().ancestor(hand, 1));
        assertEquals(s.indexOf("LeftArm"), r.chains().ancestor(hand, 2));
        // LeftShoulder has zero length and is walked past: LeftHand's third ancestor is Spine1
        assertEquals(s.indexOf("Spine1"), r.chains().ancestor(hand, 3));
    }

    @Test
    void theLiteralReadingLeavesCoincidentAncestorsOnCmu() {
        Motion m = SharedBvhData.motion("cmu/01_02_25frames.bvh");
        AncestorChains literal = AncestorChains.of(m.skeleton(), AncestorRule.LITERAL);
        int leg = m.skeleton().indexOf("LeftLeg");
        assertFalse(literal.inR(leg));
        assertEquals(m.skeleton().indexOf("LHipJoint"), literal.ancestor(leg, 2));
        assertFalse(literal.anglesDefined(leg), "LHipJoint coincides with Hips: the torsion is undefined");
        AncestorChains skip = AncestorChains.of(m.skeleton(), AncestorRule.SKIP_ZERO_LENGTH);
        for (int v = 0; v < m.skeleton().vertexCount(); v++) {
            if (!skip.inR(v) && !skip.zeroLength(v)) {
                assertTrue(skip.anglesDefined(v), m.skeleton().name(v));
            }
        }
    }

    @Test
    void straightElbowsOfTheTPoseStillRoundTrip() {
        // frame 0 of 01_01 is a T-pose: LeftArm, LeftForeArm and LeftHand are exactly collinear, so
        // the thumb's torsion needs the fallback reference point
        Motion m = SharedBvhData.motion("cmu/01_01.bvh").frames(0, 3);
        MixedRepresentation r = MixedRepresentation.of(m, AncestorRule.SKIP_ZERO_LENGTH);
        int hand = m.skeleton().indexOf("LeftHand");
        assertEquals(180.0, Math.toDegrees(r.zeta(0, hand)), 1e-9);
        double[] expected = ForwardKinematics.positionsOfAllFrames(m);
        double[] actual = r.positions();
        for (int i = 0; i < expected.length; i++) {
            assertEquals(expected[i], actual[i], 1e-9 * m.skeleton().height());
        }
    }
}
