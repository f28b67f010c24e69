package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;

/**
 * Issue 15's "acceleration no worse", the one-frame pops a viewer sees ({@link FrameAccelerations}:
 * a frame's mean acceleration over the larger of the source's and the transfer's there). Measured
 * (docs/quality.md, "The one-frame pops"): the T-pose first frame of a CMU take bent its frames 2–3
 * through the smoothing (cmu/01_02 at shoulders 1.3: 3.52 × at frame 2, now 1.2 ×); the clip floor's
 * cut of its ramp to a fraction at most the transfer frame's error stepped the fraction by 0.96 in one
 * frame (eunhoj 85_02 at spine 1.2: 156 × at frame 142 and the clip's acceleration 1.093 × against the
 * transfer's 1.006 ×, now 9.5 × and 1.018 ×).
 */
class AccelerationPopsRealFilesTest {
    @Test
    void aRotationWrittenAsAnotherEulerTripleIsNoCut() {
        // the Euler angles of this take jump 32 times (another triple of the same rotation); its motion does not
        assertArrayEquals(new int[0], cuts(SharedBvhData.motion("other/cmu_asfnames/animdrawings_cmu_new2_mawashigeri.bvh")));
        assertArrayEquals(new int[] {1}, cuts(SharedBvhData.motion("cmu/01_02_25frames.bvh")));
        // a toe turning half round in one frame is one joint's jump, not the body's
        assertArrayEquals(new int[0], cuts(SharedBvhData.motion("other/sst/animdrawings_sst_walk_circle.bvh")));
    }

    @Test
    void theSmoothingDoesNotBendATakeWithItsTPoseFrame() {
        Motion m = SharedBvhData.motion("cmu/01_02_25frames.bvh");
        DgpRun run = run(m, "shoulders=1.3");
        double[] output = FrameAccelerations.of(run.output());
        double[] source = FrameAccelerations.of(m);
        double[] transfer = FrameAccelerations.of(run.transfer());
        for (int t = 2; t <= 4; t++) {
            double ratio = output[t] / Math.max(source[t], transfer[t]);
            assertTrue(ratio <= 2, "frame " + t + ": " + ratio);
        }
    }

    @Test
    void theClipFloorsRampHasNoStep() {
        Motion m = SharedBvhData.motion("other/cmu_daz/eunhoj_85_02_daz_mixed_eol.bvh");
        DgpRun run = run(m, "spine=1.2");
        RunSummary s = run.summary();
        assertTrue(s.residual() <= s.transferResidual(), s.toString());
        FrameAccelerations.Worst worst = FrameAccelerations.worst(run.output(), m, run.transfer());
        assertTrue(worst.ratio() <= 12, "frame " + worst.frame() + ": " + worst);
        assertTrue(s.accelerationRatio() <= s.transferAccelerationRatio() + 0.02, s.toString());
    }

    @Test
    void handsThatBarelyMoveKeepTheirPriorities() {
        // 120 frames a second, the hands twice Δ apart and almost still: with an unbounded horizon the
        // interaction distance of 63 pairs a frame flipped with the direction of their tiny relative
        // motion (main: 1.311 × and 1.346 × the source's acceleration, the transfer 0.998 × and 1.011 ×)
        Motion m = SharedBvhData.motion("other/pybvh/pybvh_bvh_test3_crlf_mixed_orders.bvh");
        for (String edit : List.of("shoulders=0.7", "shoulders=1.3")) {
            RunSummary s = run(m, edit).summary();
            assertTrue(s.accelerationRatio() <= s.transferAccelerationRatio() + 0.03, edit + ": " + s);
            assertTrue(s.residual() <= s.transferResidual(), edit + ": " + s);
        }
    }

    @Test
    void aForearmsLargeCorrectionIsSmoothedWhereItIsSmooth() {
        // longer arms bend the forearms 23° off the transfer's while their own angles turn fast: averaged on the
        // joint's own side, where that correction turns with them, the clip had 1.308 × the source's acceleration
        // (issue 15 was filed at 1.27 ×, the transfer has 1.041 ×); on the parent's side, where it is smooth, 1.178 ×
        Motion m = SharedBvhData.motion("other/pybvh/pybvh_bvh_test3_crlf_mixed_orders.bvh");
        RunSummary s = run(m, "arms=1.2").summary();
        assertTrue(s.accelerationRatio() <= 1.27, s.toString());
        assertTrue(s.residual() <= s.transferResidual(), s.toString());
    }

    /** {@code m} at the one edit {@code edit} (NAME=FACTOR), the root's translation copied, the defaults. */
    static DgpRun run(Motion m, String edit) {
        Morphology morphology = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse(edit)));
        return DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1)).run(m, morphology, i -> { });
    }

    /** The frames a new segment starts at. */
    private static int[] cuts(Motion m) {
        int[] segment = DeviationSmoothing.segments(m);
        assertEquals(m.frameCount(), segment.length);
        return java.util.stream.IntStream.range(1, segment.length).filter(t -> segment[t] != segment[t - 1]).toArray();
    }
}
