package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Issue 15's "contacts at most ¼ of the transfer's error where the edit changes the hands' reach" on
 * a clip the clip floor left above it at arms 1.2 (`bvhfilesjl`: the solve's residual above the
 * transfer's, every touching frame above the transfer frame's error): the floor's contact error Σ_t Σ
 * |d' − d| over the hands' contact pairs the source has within Δ (the wrists, each fingertip with the
 * head top: {@link ContactHold.ContactFrames#error}) at most ¼ of the transfer's, the residual at most
 * the transfer's. Measured 0.167 of the transfer's; without the rows that keep the contacts
 * ({@link FloorSolves#kept}: the targets near contact the transfer's) 0.31. Likewise alpttex19
 * (the hands together on two runs of frames): 0.189; 0.345 while the floor counted every hand–hand
 * and hand–head pair and raised the protection first.
 */
class FloorContactsRealFilesTest {
    @ParameterizedTest
    @ValueSource(strings = {"other/misc/bvhfilesjl_Example_J_L_Hip.bvh", "other/misc/alpttex19_result_virtual_joints.bvh"})
    void aFlooredClipKeepsItsContacts(String file) {
        Motion m = SharedBvhData.motion(file);
        DgpSettings settings = DgpSettings.defaults();
        DgpRun run = FloorAccelerationRealFilesTest.atLongerArms(m, settings);
        RunSummary s = run.summary();
        assertTrue(s.residual() <= s.transferResidual(), s.toString());
        Skeleton target = run.output().skeleton();
        ContactHold.ContactFrames contact = ContactHold.frames(m, ContactTerms.parts(target),
                settings.delta(m.skeleton().height()));
        ForwardKinematics sourceFk = new ForwardKinematics(m.skeleton());
        ForwardKinematics outFk = new ForwardKinematics(target);
        ForwardKinematics transferFk = new ForwardKinematics(target);
        double[] sourceRow = new double[m.skeleton().channelCount()];
        double[] row = new double[target.channelCount()];
        double output = 0;
        double transfer = 0;
        for (int t = 0; t < m.frameCount(); t++) {
            double[] x = sourceFk.compute(m.copyFrame(t, sourceRow)).positions();
            output += contact.error(x, outFk.compute(run.output().copyFrame(t, row)).positions());
            transfer += contact.error(x, transferFk.compute(run.transfer().copyFrame(t, row)).positions());
        }
        assertTrue(transfer > 0, "the source's hands touch");
        assertTrue(output <= 0.25 * transfer, "contact error " + output + " against the transfer's " + transfer);
    }
}
