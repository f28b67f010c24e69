package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.dgp.FrameInstance;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

class PlantedFeetTest {
    /** The demo clip (in the repository): legs perfectly still. */
    private static Motion demo() {
        return BvhReader.read(Path.of("testdata/demo_contact.bvh")).motion();
    }

    private static List<String> names(PlantedFeet feet, Skeleton s) {
        List<String> names = new ArrayList<>();
        for (int i = 0; i < feet.count(); i++) {
            names.add(s.name(feet.vertex(i)));
        }
        return names;
    }

    @Test
    void stillFeetOfTheDemoClipArePlantedOnEveryFrame() {
        Motion m = demo();
        PlantedFeet feet = PlantedFeet.of(m, 1);
        assertEquals(List.of("LeftFoot", "LeftToeBase", "LeftToeBase_End", "RightFoot", "RightToeBase",
                "RightToeBase_End"), names(feet, m.skeleton()));
        for (int t = 0; t < m.frameCount(); t += 37) {
            for (int i = 0; i < feet.count(); i++) {
                assertEquals(1.0, feet.weight(t, i), 0.0, "frame " + t);
            }
        }
        assertThrows(IllegalArgumentException.class, () -> PlantedFeet.of(m, 3));
        assertThrows(IndexOutOfBoundsException.class, () -> feet.weight(m.frameCount(), 0));
    }

    @Test
    void aLiftedFootFadesOutAndBackWhileTheOtherStaysPlanted() {
        Motion still = demo().frames(0, 60);
        Skeleton s = still.skeleton();
        double[] values = still.values();
        int c = s.channelCount();
        // swing the left thigh forward and back over frames 20..40 (X rotation, the joint's last channel)
        int column = s.channelStart(s.indexOf("LeftUpLeg")) + 2;
        for (int t = 20; t <= 40; t++) {
            values[t * c + column] += -0.8 * Math.sin(Math.PI * (t - 20) / 20.0);
        }
        Motion lifted = Motion.ofOwned(s, still.frameTimeSeconds(), 60, values);
        PlantedFeet feet = PlantedFeet.of(lifted, 1);
        int leftToe = names(feet, s).indexOf("LeftToeBase_End");
        int rightToe = names(feet, s).indexOf("RightToeBase_End");
        assertEquals(1.0, feet.weight(5, leftToe), 0.0);
        assertEquals(0.0, feet.weight(30, leftToe), 0.0);
        assertEquals(1.0, feet.weight(55, leftToe), 0.0);
        for (int t = 0; t < 60; t++) {
            assertEquals(1.0, feet.weight(t, rightToe), 0.0, "frame " + t);
        }
    }

    @Test
    void keepFeetHoldsTheDemoFeetWhereTheTransferPutsThem() {
        Motion m = demo().frames(0, 320);
        Skeleton target = m.skeleton().withOffsets(shoulders(m.skeleton(), 0.7));
        double[] drift = new double[2];
        double[] residual = new double[2];
        double[] transferResidual = new double[2];
        // the foot terms alone: the posture terms hold the feet near the transfer too, and with the
        // edit's reach a shoulders edit does not move the legs at all
        DgpSettings noPosture = DgpSettings.defaults().withPostureWeight(0).withEditReach(false);
        List<DgpSettings> settings = List.of(noPosture.withFootWeight(0), noPosture);
        for (int k = 0; k < 2; k++) {
            DgpRun run = DistanceRetargetingTest.dgp(settings.get(k),
                    DistanceRetargetingTest.COPY).run(m, DistanceRetargetingTest.onto(m, target), i -> { });
            drift[k] = footDrift(run);
            residual[k] = run.summary().residual();
            transferResidual[k] = run.summary().transferResidual();
        }
        double height = m.skeleton().height();
        // measured on these 320 frames: 1.8 % of height without the foot terms, 0.07 % with them
        // (the solver stopped by the step-decrease rule; 5.7 % and 0.43 % over the whole clip with
        // the former relative stop)
        assertTrue(drift[0] > 0.01 * height, "without: " + drift[0]);
        assertTrue(drift[1] < 0.2 * drift[0], "with: " + drift[1] + ", without: " + drift[0]);
        assertTrue(residual[1] < 0.5 * transferResidual[1], residual[1] + " vs " + transferResidual[1]);
        assertTrue(residual[1] < 1.05 * residual[0], residual[1] + " vs " + residual[0]);
        DgpRun defaults = DistanceRetargetingTest.dgp(DgpSettings.defaults(), DistanceRetargetingTest.COPY)
                .run(m, DistanceRetargetingTest.onto(m, target), i -> { });
        assertTrue(footDrift(defaults) < 0.2 * drift[0], "defaults: " + footDrift(defaults));
    }

    @Test
    void plantedFootTermsAreAppendedToTheInterFrameTerms() {
        Motion m = demo().frames(0, 2);
        PlantedFeet feet = PlantedFeet.of(m, 1);
        double[] x = new ForwardKinematics(m.skeleton()).compute(m.frame(1)).positions().clone();
        FrameInstance none = new FrameInstance(new int[0], new int[0], new double[0], new double[0], new int[] {1},
                new double[] {1, 2, 3}, new double[] {0.5}, new double[] {1});
        FrameInstance with = new FootTerms(feet, identityFeet(feet), 3.0).addTo(none, 1, x);
        assertEquals(1 + feet.count(), with.anchorCount());
        assertEquals(1, with.anchorVertex()[0]);
        assertEquals(0.5, with.anchorTarget()[0]);
        for (int i = 0; i < feet.count(); i++) {
            int v = feet.vertex(i);
            assertEquals(v, with.anchorVertex()[1 + i]);
            assertEquals(3.0, with.anchorPriority()[1 + i]);
            assertEquals(0.0, with.anchorTarget()[1 + i]);
            for (int a = 0; a < 3; a++) {
                assertEquals(x[3 * v + a], with.anchorPosition()[3 * (1 + i) + a]);
            }
        }
    }

    /**
     * The still {@code joint_Root} at the floor's origin is the lowest point of this file's lying rest
     * pose: it is no foot and no floor. The feet are those of its sibling file whose rest pose stands
     * (the same actor, {@code root3channels}), and they are planted on some frames each.
     */
    @Test
    void aStillRootAtTheOriginIsNotTheFloorOfALyingRestPose() {
        Motion lying = SharedBvhData.motion("other/bvhio/bvhio_file2_jointRoot_6ch.bvh");
        Motion standing = SharedBvhData.motion("edge/channel_count/bvhio_test_root3channels.bvh");
        PlantedFeet feet = PlantedFeet.of(lying, 1);
        List<String> expected = List.of("Foot_L", "Toes_L", "Toes_L_End", "Foot_R", "Toes_R", "Toes_R_End");
        assertEquals(expected, names(feet, lying.skeleton()));
        assertEquals(expected, names(PlantedFeet.of(standing, 1), standing.skeleton()));
        for (int i = 0; i < feet.count(); i++) {
            double planted = 0;
            for (int t = 0; t < lying.frameCount(); t++) {
                planted += feet.weight(t, i);
            }
            assertTrue(planted > 0.1 * lying.frameCount() && planted < 0.9 * lying.frameCount(),
                    expected.get(i) + " planted on " + planted + " of " + lying.frameCount() + " frames");
        }
    }

    static double[] shoulders(Skeleton s, double factor) {
        double[] o = s.offsets();
        for (String name : List.of("LeftArm", "RightArm")) {
            int v = s.indexOf(name);
            for (int a = 0; a < 3; a++) {
                o[3 * v + a] *= factor;
            }
        }
        return o;
    }

    /** Largest distance of a foot vertex of the output from its transfer position, over all frames. */
    static double footDrift(DgpRun run) {
        PlantedFeet feet = PlantedFeet.of(run.transfer(), 1);
        ForwardKinematics fo = new ForwardKinematics(run.output().skeleton());
        ForwardKinematics ft = new ForwardKinematics(run.transfer().skeleton());
        double worst = 0;
        for (int t = 0; t < run.output().frameCount(); t++) {
            double[] o = fo.compute(run.output().frame(t)).positions();
            double[] b = ft.compute(run.transfer().frame(t)).positions();
            for (int i = 0; i < feet.count(); i++) {
                int v = 3 * feet.vertex(i);
                worst = Math.max(worst, Math.sqrt(Math.pow(o[v] - b[v], 2) + Math.pow(o[v + 1] - b[v + 1], 2)
                        + Math.pow(o[v + 2] - b[v + 2], 2)));
            }
        }
        return worst;
    }

    private static int[] identityFeet(PlantedFeet feet) {
        int[] v = new int[feet.count()];
        for (int i = 0; i < v.length; i++) {
            v[i] = feet.vertex(i);
        }
        return v;
    }
}
