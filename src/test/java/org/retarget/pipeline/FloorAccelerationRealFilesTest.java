package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;

/**
 * Issue 15's "acceleration no worse" on two clips the clip floor moves (arms 1.2; the solve's
 * residual above the transfer's): no frame's mean acceleration more than twice the larger of the
 * source's and the transfer's at that frame ({@link FrameAccelerations}), and the clip's mean
 * acceleration at most the transfer's (to EditSweep's 0.01 ×). Measured: woosubwon 1.30 and 1.046 ×
 * against the transfer's 1.056 ×, bvhfilesjl 1.64 and 1.040 × against 1.050 ×; with the solve's turns
 * about the arm bones in the rows the floor and the smoothing blend ({@link DgpSettings#twistToTransfer()}
 * off) and the floor's cut to the highest fraction below: 3.64 (frame 1513) and 1.087 ×, 1.81 and 1.061 ×.
 */
class FloorAccelerationRealFilesTest {
    @ParameterizedTest
    @ValueSource(strings = {"other/misc/woosubwon_Coda03_center_root.bvh", "other/misc/bvhfilesjl_Example_J_L_Hip.bvh"})
    void aFlooredClipHasNoAccelerationSpike(String file) {
        Motion m = SharedBvhData.motion(file);
        DgpRun run = atLongerArms(m, DgpSettings.defaults());
        DgpRun unfloored = atLongerArms(m, DgpSettings.defaults().withClipFloor(false));
        RunSummary s = run.summary();
        assertTrue(unfloored.summary().residual() > unfloored.summary().transferResidual(),
                "the floor has something to do: " + unfloored.summary());
        assertTrue(s.residual() <= s.transferResidual(), s.toString());
        FrameAccelerations.Worst worst = FrameAccelerations.worst(run.output(), m, run.transfer());
        assertTrue(worst.ratio() <= 2, "frame " + worst.frame() + ": " + worst);
        assertTrue(s.accelerationRatio() <= s.transferAccelerationRatio() + 0.01, s.toString());
    }

    /** {@code m} retargeted by {@code settings} with the arms 1.2 × as long, the root translation copied. */
    static DgpRun atLongerArms(Motion m, DgpSettings settings) {
        Morphology morphology = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("arms=1.2")));
        return DistanceRetargeting.of(settings, AngleTransfer.of(RootTranslation.COPY, 1)).run(m, morphology, i -> { });
    }
}
