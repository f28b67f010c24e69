package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.dgp.FrameInstance;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Skeleton;

class FrameSolverTest {
    private static final List<Channel> ZXY = List.of(Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION);

    /** root (positions + ZXY) → a (ZXY) → b (ZXY) → End Site: three bones of length 1 along x. */
    private static Skeleton chain() {
        Skeleton.Builder b = Skeleton.builder();
        int root = b.addJoint("root", -1, 0, 0, 0, List.of(Channel.X_POSITION, Channel.Y_POSITION, Channel.Z_POSITION,
                Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION));
        int a = b.addJoint("a", root, 1, 0, 0, ZXY);
        int c = b.addJoint("b", a, 1, 0, 0, ZXY);
        b.addEndSite(c, 1, 0, 0);
        return b.build();
    }

    @Test
    void findsTheBendThatRealisesTheTargetDistancesFromAStraightStart() {
        Skeleton s = chain();
        // the targets: the chain with joint a bent by 0.6 rad about z; start straight
        double[] bent = new double[s.channelCount()];
        bent[s.channelStart(1)] = 0.6;
        double[] x = new ForwardKinematics(s).compute(bent).positions().clone();
        int[] pa = {0, 0, 0, 1, 1, 2};
        int[] pb = {1, 2, 3, 2, 3, 3};
        double[] target = new double[pa.length];
        double[] priority = new double[pa.length];
        for (int e = 0; e < pa.length; e++) {
            target[e] = ForwardKinematics.distance(x, pa[e], pb[e]);
            priority[e] = 1;
        }
        FrameInstance terms = new FrameInstance(pa, pb, target, priority, new int[0], new double[0], new double[0],
                new double[0]);
        FrameSolver solver = new FrameSolver(DgpSettings.defaults(), DgpSettings.defaults().spg()
                .withStepDecreaseTolerance(0).withProjectedGradientTolerance(1e-12), s, new int[] {0, 1, 2, 3}, false, null, null);
        // start bent elsewhere (a straight chain is a saddle: zero gradient)
        double[] straight = new double[s.channelCount()];
        double[] theta0 = new double[solver.columns().length];
        theta0[3] = -0.2;
        theta0[6] = 0.1;
        solver.prepare(straight, theta0);
        FrameSolver.Solution r = solver.solve(0, terms, straight, new ForwardKinematics(s).compute(straight).positions(), theta0,
                true);
        assertTrue(r.iterations() > 0 && r.evaluations() > r.iterations() / 2, r.toString());
        assertTrue(r.stress() < 1e-12, r.toString());
        double[] row = straight.clone();
        for (int j = 0; j < solver.columns().length; j++) {
            row[solver.columns()[j]] = r.theta()[j];
        }
        // distances only fix the shape up to a rigid motion: compare the angle at joint a
        double[] y = new ForwardKinematics(s).compute(row).positions();
        assertEquals(target[1], ForwardKinematics.distance(y, 0, 2), 1e-6);
    }

    @Test
    void jointsWithNothingOfTheInstanceBelowThemArePinnedAtTheTransfer() {
        Skeleton s = chain();
        int[] columns = {3, 4, 5, 6, 7, 8, 9, 10, 11};
        // only the root and a are in the instance: b (whose only child is its End Site, vertex 3) is pinned,
        // and so is a (nothing of the instance strictly below it but b, which is not in it)
        boolean[] pinned = FrameSolver.pinnedVariables(s, columns, new int[] {0, 1}, null);
        assertArrayEquals(new boolean[] {false, false, false, true, true, true, true, true, true}, pinned);
        FrameSolver solver = new FrameSolver(DgpSettings.defaults(), DgpSettings.defaults().spg(), s, new int[] {0, 1},
                false, null, null);
        double[] transfer = new double[s.channelCount()];
        transfer[6] = 0.4;
        double[] theta0 = new double[columns.length];
        theta0[3] = -1;
        solver.prepare(transfer, theta0);
        assertEquals(0.4, theta0[3]);
        assertArrayEquals(new boolean[] {false, false, false, false, false, false, false, false, false},
                FrameSolver.pinnedVariables(s, columns, new int[] {0, 1, 2, 3}, null));
    }

    @Test
    void thePreconditionerIsTheInverseDiagonalFlooredAtAFractionOfItsLargest() {
        Skeleton s = chain();
        double[] x = new ForwardKinematics(s).compute(new double[s.channelCount()]).positions().clone();
        FrameInstance terms = new FrameInstance(new int[] {0}, new int[] {3}, new double[] {2.5}, new double[] {1},
                new int[0], new double[0], new double[0], new double[0]);
        org.retarget.dgp.Stress stress = new org.retarget.dgp.Stress(s);
        stress.setFrame(terms, new double[s.channelCount()]);
        double[] theta = new double[stress.variableCount()];
        // bent at a and b (straight, no distance changes to first order)
        theta[3] = 0.5;
        theta[6] = -0.4;
        double[] h = stress.kinematicDiagonal(theta, new double[theta.length]).clone();
        double[] scale = new double[theta.length];
        FrameSolver.preconditioner(stress, theta, 0, scale);
        double max = 0;
        for (double v : h) {
            max = Math.max(max, v);
        }
        assertTrue(max > 0, "the pair across the chain moves with the joints");
        for (int j = 0; j < h.length; j++) {
            assertEquals(1 / Math.max(h[j], DgpSettings.PRECONDITIONER_FLOOR * max), scale[j], 1e-12 / max, "" + j);
        }
        assertEquals(0, x[1], 0.0);
    }
}
