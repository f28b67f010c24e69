package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;

/**
 * Issue 15's "contacts at most ¼ of the transfer's error where the edit changes the hands' reach" on
 * CMU 13_26 at all 0.9 + shoulders 0.7, a clip the clip floor leaves alone: the right index tip comes
 * within 10 % of height of the head top on four frames (1326–1329) at the end of an approach, over
 * which each frame's solve stops after a few evaluations and the hand trails its target (0.670 of
 * the transfer's contact error); the touching run solved on to tighter stops
 * ({@link ClipFloor#solvedOnRuns}) keeps it. Measured 0.121 of the transfer's. And the tighter stop
 * is not solved on a run where the looser one broke the rule: on the dog {@code D1_010} at arms 1.2,
 * where the 0.1 × re-solve of each touching run solved on reaches a frame above both its own and the
 * transfer frame's error, the 0.01 × solve re-solves no frame (it re-solved 4 when solved on every run).
 */
class TouchingRunsRealFilesTest {
    @Test
    void aHandThatTrailsOverTheApproachReachesTheHead() {
        Motion m = SharedBvhData.motion("cmu/13_26_gzcommon.bvh");
        Morphology morphology = Morphology.identity(m.skeleton())
                .scaled(List.of(MorphologySpec.parse("all=0.9"), MorphologySpec.parse("shoulders=0.7")));
        DgpRun run = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1))
                .run(m, morphology, i -> { });
        RunSummary s = run.summary();
        assertTrue(s.residual() <= s.transferResidual(), s.toString());
        double dgp = ContactHoldTest.contactError(m, run.output());
        double transfer = ContactHoldTest.contactError(m, run.transfer());
        assertTrue(dgp <= 0.25 * transfer, "contacts " + dgp + " against the transfer's " + transfer);
        assertTrue(s.accelerationRatio() <= s.transferAccelerationRatio() + 0.01, s.toString());
    }

    @Test
    void aTighterStopIsNotSolvedWhereTheLooserBrokeTheRule() {
        FrameLog log = AccelerationPopsRealFilesTest.run(
                SharedBvhData.motion("other/quadruped_dog/rubtsov_mann_dog_D1_010_KAN01_002.bvh"), "arms=1.2").frames();
        assertTrue(log.touchingRunResolves(0) > 0, "the 0.1 x re-solve solved no frame");
        assertEquals(0, log.touchingRunResolves(1), "frames the 0.01 x re-solve solved");
    }
}
