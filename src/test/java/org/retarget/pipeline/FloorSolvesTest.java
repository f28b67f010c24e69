package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.retarget.dgp.DynDgp;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

class FloorSolvesTest {
    /**
     * On every frame of a clip whose shoulders 0.7 solve is above the transfer's residual, the
     * improved transfer's ({@link FloorSolves#improved}, solved on the solve's instance: its horizon
     * bounded) error on the paper's instance (unbounded: the floor's measure) is at most the
     * transfer's, and below it on most frames (measured: 1 % lower or more on every one of the 108
     * frames, the clip's Σ error 0.73 of the transfer's); the joints the edit does not reach keep the
     * transfer's angles.
     */
    @Test
    void theImprovedTransferIsNeverAboveTheTransferAndKeepsTheHeldJoints() {
        EditedClip clip = EditedClip.of("other/misc/alpttex19_result_virtual_joints.bvh", "shoulders=0.7");
        Motion m = clip.motion();
        Skeleton t = clip.target();
        DynDgp dgp = clip.dgp();
        DynDgp paper = dgp.withInteractionHorizon(Double.POSITIVE_INFINITY);
        FrameSolver solver = clip.solver();
        PostureTerms posture = PostureTerms.of(t, dgp.targetVertices(),
                clip.settings().postureWeight() * dgp.balancedAnchorWeight(), PostureTerms.TRUNK_FACTOR);
        FloorSolves descent = new FloorSolves(solver, solver, solver, dgp, posture, null, null, new FrameLog(m.frameCount()));
        Motion transfer = clip.transfer();
        ForwardKinematics sourceFk = new ForwardKinematics(clip.source());
        ForwardKinematics transferFk = new ForwardKinematics(t);
        ForwardKinematics improvedFk = new ForwardKinematics(t);
        double[] previous = null;
        double[] sums = new double[3];
        double improvedTotal = 0;
        double transferTotal = 0;
        int lower = 0;
        int[] columns = clip.columns();
        boolean[] pinned = clip.pinned();
        for (int f = 0; f < m.frameCount(); f++) {
            double[] x = sourceFk.compute(m.frame(f)).positions().clone();
            double[] transferRow = transfer.frame(f);
            double[] z = transferFk.compute(transferRow).positions();
            double[] row = descent.improved(f, previous == null ? x : previous, x, transferRow, z);
            paper.pairSums(previous == null ? x : previous, x, improvedFk.compute(row).positions(), z, sums);
            assertTrue(sums[1] <= sums[2], "frame " + f + ": " + sums[1] + " against the transfer's " + sums[2]);
            lower += sums[1] < 0.99 * sums[2] ? 1 : 0;
            improvedTotal += sums[1];
            transferTotal += sums[2];
            for (int j = 0; j < columns.length; j++) {
                if (pinned[j]) {
                    assertEquals(transferRow[columns[j]], row[columns[j]], 0, "frame " + f + " column " + columns[j]);
                }
            }
            previous = x;
        }
        assertTrue(lower > m.frameCount() / 2, lower + " of " + m.frameCount() + " frames lower");
        assertTrue(improvedTotal < 0.9 * transferTotal, improvedTotal + " against " + transferTotal);
    }
}
