package org.retarget.analysis;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

class ContactsTest {

    @ParameterizedTest(name = "{0} is {1}")
    @CsvSource({
        "LeftHand, HAND", "LeftHandIndex1_End, HAND", "LThumb, HAND", "LeftFingerBase, HAND", "RThumb_End, HAND",
        "mixamorig:RightHandPinky3, HAND", "lIndex2, HAND", "lMid1, HAND", "l_wrist, HAND", "lhand, HAND",
        "J_L_Hand, HAND", "Bip01 L Finger0, HAND", "LeftInHandRing, HAND", "Hand_L, HAND",
        "Head, HEAD", "Head_End, HEAD", "HeadTop_End, HEAD", "head_JNT, HEAD", "mixamorig:Head, HEAD",
        "LeftLeg, KNEE", "RightLeg, KNEE", "lShin, KNEE", "ltibia, KNEE", "l_low_leg, KNEE", "LoLeg_L, KNEE",
        "CC_Base_L_Calf, KNEE", "LKnee, KNEE", "J_L_Knee, KNEE",
        "LeftFoot, FOOT", "LeftToeBase, FOOT", "LeftToeBase_End, FOOT", "lFoot, FOOT", "RAnkle, FOOT",
        "lToe, FOOT", "J_L_Ankle, FOOT", "lMetatarsals, FOOT",
        "Hips, NONE", "LHipJoint, NONE", "LeftUpLeg, NONE", "LeftArm, NONE", "LeftForeArm, NONE",
        "LeftShoulder, NONE", "Neck1, NONE", "Spine1, NONE", "LowerBack, NONE", "lThighBend, NONE",
        "l_up_leg, NONE", "lfemur, NONE", "MiddleSpine, NONE", "lShldr, NONE", "lEyelidUpper, NONE",
        "tongue04, NONE", "BN_Ear_L, NONE", "Tail1, NONE", "lowerJaw, NONE", "LeftCollar, NONE"
    })
    void partByNameAcrossConventions(String name, ContactPart expected) {
        assertEquals(expected, Contacts.partByName(name));
    }

    @Test
    void wordsSplitAtCaseChangesSeparatorsAndDigits() {
        assertEquals(List.of("l", "hip", "joint"), Contacts.words("LHipJoint"));
        assertEquals(List.of("left", "hand", "index"), Contacts.words("mixamorig:LeftHandIndex1"));
        assertEquals(List.of("cc", "base", "l", "calf"), Contacts.words("CC_Base_L_Calf"));
    }

    @Test
    void treeDistanceCountsEdges() {
        Skeleton s = SyntheticSkeletons.humanoid(1);
        assertEquals(4, s.tree().edges(s.indexOf("LeftHand"), s.indexOf("RightHand")));
        assertEquals(6, s.tree().edges(s.indexOf("LeftHand_End"), s.indexOf("RightHand_End")));
        assertEquals(0, s.tree().edges(3, 3));
        assertEquals(1, s.tree().edges(s.indexOf("Head"), s.indexOf("Head_End")));
    }

    @Test
    void candidatePairsSkipOwnPartAndNearPairs() {
        Skeleton s = SyntheticSkeletons.humanoid(1);
        List<String> pairs = new ArrayList<>();
        int[][] candidates = Contacts.candidatePairs(s, 4);
        for (int i = 0; i < candidates[0].length; i++) {
            pairs.add(s.name(candidates[0][i]) + "-" + s.name(candidates[1][i]));
        }
        assertTrue(pairs.contains("LeftHand-RightHand"), pairs.toString());
        assertTrue(pairs.contains("Head-LeftHand"), pairs.toString());
        assertTrue(pairs.contains("LeftLeg-RightLeg"), pairs.toString());
        // LeftLeg → LeftFoot → LeftFoot_End: 2 bones, and the same leg
        assertFalse(pairs.contains("LeftLeg-LeftFoot_End"), pairs.toString());
        // Chest and arms are not contact-prone
        assertFalse(pairs.stream().anyMatch(p -> p.contains("Chest") || p.contains("Arm")), pairs.toString());
        // a hand never touches its own End Site
        assertFalse(pairs.contains("LeftHand-LeftHand_End"), pairs.toString());
    }

    private static double[] ramp(int frames, double peakDegrees) {
        double[] theta = new double[frames];
        for (int t = 0; t < frames; t++) {
            double u = (double) t / (frames - 1);
            theta[t] = peakDegrees * (1 - Math.abs(2 * u - 1));
        }
        return theta;
    }

    @Test
    void handsMeetingGiveTheAnalyticSpan() {
        Skeleton s = SyntheticSkeletons.humanoid(1);
        double[] theta = ramp(241, 121);
        Motion m = SyntheticSkeletons.armsTurning(s, theta);
        double threshold = Contacts.threshold(s, ContactOptions.defaults());
        assertEquals(0.05 * 9, threshold, 1e-12);
        int first = -1;
        int last = -1;
        int minFrame = -1;
        double min = Double.POSITIVE_INFINITY;
        for (int t = 0; t < theta.length; t++) {
            double d = Math.abs(2 + 4 * Math.cos(Math.toRadians(theta[t])));
            if (d < threshold) {
                first = first < 0 ? t : first;
                last = t;
                if (d < min) {
                    min = d;
                    minFrame = t;
                }
            }
        }
        ContactSpan span = only(Contacts.detect(m), "LeftHand", "RightHand");
        assertEquals(first, span.firstFrame());
        assertEquals(last, span.lastFrame());
        assertEquals(min, span.minDistance(), 1e-9);
        assertEquals(minFrame, span.minFrame());
        assertTrue(span.lastFrame() - span.firstFrame() > 10, span.toString());
        // beyond 120° the hands pass through each other and apart again: two spans
        List<ContactSpan> twice = Contacts.detect(SyntheticSkeletons.armsTurning(s, ramp(241, 130))).stream()
                .filter(c -> c.nameA().equals("LeftHand") && c.nameB().equals("RightHand")).toList();
        assertEquals(2, twice.size(), twice.toString());
    }

    @Test
    void gapsUpToTheMergeLengthAreMerged() {
        Skeleton s = SyntheticSkeletons.humanoid(1);
        // in contact (120°) for 10 frames, apart (90°) for 3 frames, in contact again for 10 frames
        double[] theta = new double[30];
        for (int t = 0; t < theta.length; t++) {
            theta[t] = t < 5 ? 0 : t < 15 ? 120 : t < 18 ? 90 : t < 28 ? 120 : 0;
        }
        Motion m = SyntheticSkeletons.armsTurning(s, theta);
        ContactSpan merged = only(Contacts.detect(m, ContactOptions.defaults().withMergeGapFrames(3)),
                "LeftHand", "RightHand");
        assertEquals(5, merged.firstFrame());
        assertEquals(27, merged.lastFrame());
        List<ContactSpan> split = Contacts.detect(m, ContactOptions.defaults().withMergeGapFrames(2)).stream()
                .filter(c -> c.nameA().equals("LeftHand") && c.nameB().equals("RightHand")).toList();
        assertEquals(2, split.size(), split.toString());
        assertEquals(14, split.get(0).lastFrame());
        assertEquals(18, split.get(1).firstFrame());
    }

    @Test
    void streamingAndPrecomputedPositionsAgree() {
        Skeleton s = SyntheticSkeletons.humanoid(1);
        Motion m = SyntheticSkeletons.armsTurning(s, ramp(101, 125));
        assertEquals(Contacts.detect(m, ContactOptions.defaults()),
                Contacts.detect(s, ForwardKinematics.positionsOfAllFrames(m), ContactOptions.defaults()));
    }

    @Test
    void measureOnAnotherMorphology() {
        Skeleton s = SyntheticSkeletons.humanoid(1);
        Motion m = SyntheticSkeletons.armsTurning(s, ramp(121, 120));
        ContactSpan span = only(Contacts.detect(m), "LeftHand", "RightHand");
        PairDistance same = Contacts.measure(span, m);
        assertEquals(span.minDistance(), same.min(), 1e-12);
        assertEquals(span.minFrame(), same.minFrame());
        assertTrue(same.mean() >= same.min() && same.max() >= same.mean());
        // clavicle-like offsets 1.5 instead of 1: hands end up 2 × 0.5 further apart at the same angles
        Motion wider = m.onSkeleton(SyntheticSkeletons.humanoid(1.5));
        PairDistance transferred = Contacts.measure(span, wider);
        assertEquals(1.0, transferred.min(), 1e-9);
        double mean = 0;
        for (int t = span.firstFrame(); t <= span.lastFrame(); t++) {
            double d = 3 + 4 * Math.cos(m.value(t, s.channelStart(s.indexOf("LeftArm")) + 1));
            mean += Math.abs(d);
        }
        assertEquals(mean / span.frameCount(), transferred.mean(), 1e-9);
        assertThrows(IllegalArgumentException.class, () -> Contacts.measure(span, m.frames(0, span.lastFrame())));
    }

    @Test
    void optionsRejectNonsense() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new ContactOptions(0, 4, 4));
        assertEquals("contact threshold must be > 0, was 0.0", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new ContactOptions(0.05, -1, 4));
    }

    static ContactSpan only(List<ContactSpan> spans, String a, String b) {
        List<ContactSpan> matching = spans.stream()
                .filter(c -> c.nameA().equals(a) && c.nameB().equals(b)).toList();
        assertEquals(1, matching.size(), "spans of " + a + "-" + b + " in " + spans);
        return matching.get(0);
    }
}
