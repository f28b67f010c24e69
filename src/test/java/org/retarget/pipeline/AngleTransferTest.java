package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

class AngleTransferTest {
    private static final List<Channel> SIX = List.of(Channel.X_POSITION, Channel.Y_POSITION, Channel.Z_POSITION,
            Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION);

    /** Root → Mid (6 channels, position channels carry its bone) → End Site. */
    private static Motion sixChannelChain() {
        Skeleton.Builder b = Skeleton.builder();
        int root = b.addJoint("Root", -1, 0, 0, 0, SIX);
        int mid = b.addJoint("Mid", root, 0, 2, 0, SIX);
        b.addEndSite(mid, 0, 3, 0);
        Skeleton s = b.build();
        double[] values = {
            1, 10, 2, 0.1, 0.2, 0.3, 0, 2, 0, 0.4, 0.5, 0.6,
            3, 11, 4, 0.2, 0.3, 0.4, 0, 2.5, 0, 0.5, 0.6, 0.7};
        return Motion.ofOwned(s, 0.01, 2, values);
    }

    @Test
    void identityCopiesEveryValue() {
        Motion m = sixChannelChain();
        Motion out = AngleTransfer.of(RootTranslation.COPY, 1).transfer(m, Morphology.identity(m.skeleton()));
        assertArrayEquals(m.values(), out.values(), 0.0);
        assertEquals(m.frameTimeSeconds(), out.frameTimeSeconds(), 0.0);
    }

    @Test
    void positionChannelsOfNonRootJointsScaleWithTheirBone() {
        Motion m = sixChannelChain();
        Morphology half = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("Root=0.5")));
        Motion out = AngleTransfer.of(RootTranslation.COPY, 1).transfer(m, half);
        double[] expected = m.values();
        for (int t = 0; t < 2; t++) {
            for (int k = 6; k < 9; k++) {
                expected[12 * t + k] *= 0.5;
            }
        }
        assertArrayEquals(expected, out.values(), 1e-15);
        assertEquals(1.0, out.skeleton().offset(1, 1), 0.0);
    }

    @Test
    void rootTranslationScaleNeedsAPositiveHipHeight() {
        Motion m = sixChannelChain();
        // Rest pose along y: root 0, Mid 2, End 5: the root is the lowest point, hip height 0.
        RootTranslation.NoHipHeight e = assertThrows(RootTranslation.NoHipHeight.class,
                () -> AngleTransfer.of(RootTranslation.SCALE, 1).transfer(m, Morphology.identity(m.skeleton())));
        assertEquals("Root is not above the lowest point of the rest pose along y (hip height 0.0)", e.getMessage());
        assertEquals(-1, e.standingAxis());
    }

    /**
     * Bandai Namco's layout: a still joint_Root on the floor, the translation on Hips below it, legs
     * hanging from Hips. The hip height is Hips' above its own subtree's lowest point (the former
     * one, joint_Root's, was 0 and refused), and Hips' position channels are what is scaled.
     */
    @Test
    void aStillFloorRootLeavesTheHipHeightAndTheScalingToThePelvis() {
        Skeleton.Builder b = Skeleton.builder();
        int root = b.addJoint("joint_Root", -1, 0, 0, 0, SIX);
        int hips = b.addJoint("Hips", root, 0, 4, 0, SIX);
        int thigh = b.addJoint("LeftUpLeg", hips, 1, 0, 0, SIX);
        int shin = b.addJoint("LeftLeg", thigh, 0, -2, 0, SIX);
        b.addEndSite(shin, 0, -2, 0);
        Skeleton s = b.build();
        int c = s.channelCount();
        double[] values = new double[2 * c];
        for (int t = 0; t < 2; t++) {
            // joint_Root still at 0; Hips walks along x at height 4; the others repeat their OFFSETs
            for (int v = 1; v < 4; v++) {
                for (int a = 0; a < 3; a++) {
                    values[t * c + s.channelStart(v) + a] = s.offset(v, a);
                }
            }
            values[t * c + s.channelStart(hips)] = 3.0 * t;
        }
        Motion m = Motion.ofOwned(s, 1 / 30.0, 2, values);
        assertEquals(hips, RootTranslation.translatedJoint(s, m.values(), 2));
        assertEquals(4.0, RootTranslation.hipHeight(s, 1, hips), 0.0);
        Motion out = AngleTransfer.of(RootTranslation.SCALE, 1)
                .transfer(m, Morphology.identity(s).scaled(List.of(new MorphologySpec("LeftUpLeg", 1.5))));
        // the shin (the LeftUpLeg bone, 2 -> 3) and the hip height (4 -> 5) scale; Hips' channels by 5/4
        assertEquals(5.0, out.value(1, s.channelStart(hips) + 1), 1e-12);
        assertEquals(3.0 * 1.25, out.value(1, s.channelStart(hips)), 1e-12);
        assertEquals(0.0, out.value(1, s.channelStart(root) + 1), 0.0);
    }

    /**
     * Bandai Namco's {@code joint_Root} file lies in its rest pose (legs along ±x, rest hip height
     * along y 3.5 % of the height): the rest poses' ratio was 1 and the pelvis stayed where it was
     * with legs 1.2 times as long. Measured in the clip's poses, the pelvis rises with the legs: its
     * height above the floor is 1.2 times the source's over the clip.
     */
    @Test
    void aLyingRestPoseScalesTheTranslationByTheHipHeightInTheClipsPoses() {
        Motion m = BvhReader.read(org.retarget.bvh.SharedBvhData.file("other/bvhio/bvhio_file2_jointRoot_6ch.bvh"))
                .motion();
        Skeleton s = m.skeleton();
        int hips = s.indexOf("Hips");
        assertEquals(hips, RootTranslation.translatedJoint(s, m.values(), m.frameCount()));
        Motion out = AngleTransfer.of(RootTranslation.SCALE, 1)
                .transfer(m, Morphology.identity(s).scaled(List.of(MorphologySpec.parse("legs=1.2"))));
        ForwardKinematics a = new ForwardKinematics(s);
        ForwardKinematics b = new ForwardKinematics(out.skeleton());
        double[] ratios = new double[m.frameCount()];
        for (int t = 0; t < m.frameCount(); t++) {
            ratios[t] = b.compute(out.frame(t)).positions()[3 * hips + 1] / a.compute(m.frame(t)).positions()[3 * hips + 1];
        }
        java.util.Arrays.sort(ratios);
        assertEquals(1.2, ratios[ratios.length / 2], 0.03, "median ratio of the pelvis heights");
        assertEquals(1.2, ratios[ratios.length / 10], 0.05, "10th percentile");
        assertEquals(1.2, ratios[ratios.length * 9 / 10], 0.05, "90th percentile");
        assertTrue(RootTranslation.standsInPoses(m, 1, hips));
        assertFalse(RootTranslation.standsInPoses(m, 0, hips), "along x the clip does not stand");
    }

    /**
     * The oracle for a real clip: scale every bone by s with the root translation scaled too, and the
     * world positions of every vertex on every frame are s times the original ones, shifted by
     * (1 − s) times frame 0's horizontal root position.
     */
    @Test
    void uniformScalingWithScaledRootScalesEveryPosition() {
        Path file = SharedBvhData.file("cmu/02_02_javabvhparser.bvh");
        Motion m = BvhReader.read(file).motion();
        double s = 1.3;
        Morphology big = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("all=" + s)));
        Motion out = AngleTransfer.of(RootTranslation.SCALE, 1).transfer(m, big);
        ForwardKinematics a = new ForwardKinematics(m.skeleton());
        ForwardKinematics b = new ForwardKinematics(out.skeleton());
        double x0 = m.value(0, 0);
        double z0 = m.value(0, 2);
        double tolerance = 1e-9 * m.skeleton().height();
        for (int t = 0; t < m.frameCount(); t++) {
            double[] p = a.compute(m.frame(t)).positions();
            double[] q = b.compute(out.frame(t)).positions();
            for (int v = 0; v < m.skeleton().vertexCount(); v++) {
                assertEquals(s * p[3 * v] + (1 - s) * x0, q[3 * v], tolerance);
                assertEquals(s * p[3 * v + 1], q[3 * v + 1], tolerance);
                assertEquals(s * p[3 * v + 2] + (1 - s) * z0, q[3 * v + 2], tolerance);
            }
        }
    }
}
