package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Motion;

/**
 * Issue 15's "contacts at most ¼ of the transfer's error where the edit changes the hands' reach" on
 * a quadruped at arms 1.2 whose clip the floor leaves alone (its residual below the transfer's): the
 * front paws come within Δ on one frame only (frame 3 of 155, 9.3 % of height, 21 % two frames
 * before), where the solve keeps them (0.41 % of height off against the transfer's 2.19) and the
 * smoothing, averaging in the frames around, did not (1.38, 0.63 of the transfer's): the frame is
 * re-solved from the smoothed row ({@link ContactResolve}). Measured 0.167 of the transfer's.
 */
class ContactResolveRealFilesTest {
    @Test
    void aContactOfOneFrameSurvivesTheSmoothing() {
        Motion m = SharedBvhData.motion("other/quadruped_dog/rubtsov_mann_dog_D1_010_KAN01_002.bvh");
        DgpRun run = FloorAccelerationRealFilesTest.atLongerArms(m, DgpSettings.defaults());
        RunSummary s = run.summary();
        assertTrue(s.residual() <= s.transferResidual(), s.toString());
        double dgp = ContactHoldTest.contactError(m, run.output());
        double transfer = ContactHoldTest.contactError(m, run.transfer());
        assertTrue(dgp <= 0.25 * transfer, "contacts " + dgp + " against the transfer's " + transfer);
        assertTrue(s.accelerationRatio() <= s.transferAccelerationRatio(), s.toString());
    }
}
