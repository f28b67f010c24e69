package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.retarget.bvh.BvhFormatException;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Issue 15 on the two shared files whose root does not carry the translation: a still
 * {@code joint_Root} at the floor's origin (3 rotation channels, or 6 that never change) with the
 * translated {@code Hips} below it. The joint above the translated one only places the clip: dgp
 * keeps the feet where the transfer plants them on a legs edit (before, the distances from that
 * point — metres away as the actor walks — bent the legs: planted feet sliding 2.6 × the transfer's),
 * and a spine edit neither lifts the clip off the floor nor turns the hips.
 */
class TranslatedHipsRealFilesTest {
    private static DgpRun run(Motion m, RootTranslation root, String spec) {
        Morphology morphology = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse(spec)));
        return DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(root, 1)).run(m, morphology, i -> { });
    }

    @ParameterizedTest
    @ValueSource(strings = {"edge/channel_count/bvhio_test_root3channels.bvh", "other/bvhio/bvhio_file2_jointRoot_6ch.bvh"})
    void aLegsEditSlidesThePlantedFeetAtMostAsFarAsTheTransfer(String file) {
        Motion m = SharedBvhData.motion(file);
        assertEquals("Hips", m.skeleton().name(RootTranslation.translatedJoint(m)));
        DgpRun run = run(m, RootTranslation.SCALE, "legs=0.8");
        PlantedFeet feet = PlantedFeet.of(m, 1);
        double dgp = slide(run.output(), feet);
        double transfer = slide(run.transfer(), feet);
        assertTrue(feet.count() > 0 && transfer > 0, "planted feet " + feet.count() + ", transfer slide " + transfer);
        assertTrue(dgp <= transfer, "planted feet slide " + dgp + " per frame against the transfer's " + transfer);
    }

    @ParameterizedTest
    @ValueSource(strings = {"edge/channel_count/bvhio_test_root3channels.bvh", "other/bvhio/bvhio_file2_jointRoot_6ch.bvh"})
    void aLegsEditMovesOnlyTheLegs(String file) {
        Motion m = SharedBvhData.motion(file);
        assertEquals("Hips", m.skeleton().name(RootTranslation.translatedJoint(m)));
        DgpRun run = run(m, RootTranslation.SCALE, "legs=0.8");
        assertTrue(run.summary().residual() <= run.summary().transferResidual(), run.summary().toString());
        // only the legs move: the rest of the body, joint_Root included, keeps the transfer's angles
        Skeleton s = m.skeleton();
        for (int v = 0; v < s.vertexCount(); v++) {
            boolean leg = false;
            for (int p = v; p >= 0 && !leg; p = s.parent(p)) {
                leg = s.name(p).startsWith("UpperLeg");
            }
            for (int k = 0; k < s.channelCount(v) && !leg; k++) {
                int c = s.channelStart(v) + k;
                for (int t = 0; t < m.frameCount(); t++) {
                    assertEquals(run.transfer().value(t, c), run.output().value(t, c), 1e-12, s.name(v) + " frame " + t);
                }
            }
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"edge/channel_count/bvhio_test_root3channels.bvh", "other/bvhio/bvhio_file2_jointRoot_6ch.bvh"})
    void aSpineEditLeavesTheTranslationAndTheHips(String file) {
        Motion m = SharedBvhData.motion(file);
        Skeleton s = m.skeleton();
        int hips = RootTranslation.translatedJoint(m);
        DgpRun run = run(m, RootTranslation.COPY, "spine=1.2");
        for (int k = 0; k < s.channelCount(hips); k++) {
            int c = s.channelStart(hips) + k;
            for (int t = 0; t < m.frameCount(); t++) {
                double expected = s.channel(hips, k).isRotation() ? run.transfer().value(t, c) : m.value(t, c);
                assertEquals(expected, run.output().value(t, c), 1e-12, s.name(hips) + " channel " + k + " frame " + t);
                if (!s.channel(hips, k).isRotation()) {
                    assertEquals(m.value(t, c), run.transfer().value(t, c), 1e-12, "the transfer's translation, frame " + t);
                }
            }
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"edge/channel_count/bvhio_test_root3channels.bvh", "other/bvhio/bvhio_file2_jointRoot_6ch.bvh"})
    void thePapersSettingsKeepTheJointAboveTheHipsAtTheTransfersAngles(String file) {
        // not in the instance, joint_Root's turn is free of every distance: solved, it swung the actor metres
        Motion m = SharedBvhData.motion(file).frames(0, 60);
        Skeleton s = m.skeleton();
        Morphology morphology = Morphology.identity(s).scaled(List.of(MorphologySpec.parse("legs=0.8")));
        DgpRun run = DistanceRetargeting.of(DgpSettings.defaults().paperLiteral(), AngleTransfer.of(RootTranslation.SCALE, 1))
                .run(m, morphology, i -> { });
        int root = s.parent(RootTranslation.translatedJoint(m));
        for (int k = 0; k < s.channelCount(root); k++) {
            int c = s.channelStart(root) + k;
            for (int t = 0; t < m.frameCount(); t++) {
                assertEquals(run.transfer().value(t, c), run.output().value(t, c), 1e-12, s.name(root) + " frame " + t);
            }
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"edge/channel_count/bvhio_test_root3channels.bvh", "other/bvhio/bvhio_file2_jointRoot_6ch.bvh"})
    void aOneFrameClipTakesTheHipsForTheTranslatedJoint(String file) {
        // nothing moves in one frame: joint_Root (no position channels, or 6 at 0) still only places the clip
        Motion m = SharedBvhData.motion(file).frames(0, 1);
        assertEquals("Hips", m.skeleton().name(RootTranslation.translatedJoint(m)));
        DgpRun run = run(m, RootTranslation.COPY, "spine=1.2");
        Skeleton s = m.skeleton();
        int hips = RootTranslation.translatedJoint(m);
        for (int k = 0; k < s.channelCount(hips); k++) {
            int c = s.channelStart(hips) + k;
            if (!s.channel(hips, k).isRotation()) {
                assertEquals(m.value(0, c), run.output().value(0, c), 1e-12, "Hips channel " + k);
            }
        }
    }

    @Test
    void everySharedClipsFirstFrameAloneHasTheClipsTranslatedJoint() {
        List<String> differ = new ArrayList<>();
        for (Path p : SharedBvhData.files("cmu", "edge", "other")) {
            Motion m;
            try {
                m = BvhReader.read(p).motion();
            } catch (BvhFormatException e) {
                continue; // the malformed files
            }
            int clip = RootTranslation.translatedJoint(m);
            int first = RootTranslation.translatedJoint(m.frames(0, Math.min(1, m.frameCount())));
            if (clip != first) {
                differ.add(SharedBvhData.relative(p) + ": " + m.skeleton().name(clip) + ", first frame " + m.skeleton().name(first));
            }
        }
        assertTrue(differ.isEmpty(), String.join("; ", differ));
    }

    /** Mean horizontal (x, z) travel per frame of the vertices {@code feet} has planted on both frames. */
    private static double slide(Motion out, PlantedFeet feet) {
        double[] x = ForwardKinematics.positionsOfAllFrames(out);
        int n = 3 * out.skeleton().vertexCount();
        double sum = 0;
        int count = 0;
        for (int t = 1; t < out.frameCount(); t++) {
            for (int i = 0; i < feet.count(); i++) {
                if (feet.weight(t, i) > 0.5 && feet.weight(t - 1, i) > 0.5) {
                    int a = t * n + 3 * feet.vertex(i);
                    int b = a - n;
                    sum += Math.hypot(x[a] - x[b], x[a + 2] - x[b + 2]);
                    count++;
                }
            }
        }
        return count == 0 ? 0 : sum / count;
    }
}
