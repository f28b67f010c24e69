package org.retarget.pipeline;

import java.util.function.Supplier;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Skeleton;

/**
 * Rows re-solved near contact and blended in (not in the paper), frame by frame in order: frame t's
 * row re-solved ({@link FloorSolves#resolved}: the stage's terms but the feet's, from the row itself,
 * the inter-frame terms tied to the previous frame's output) and moved the fraction n_t along the
 * geodesic to its re-solved row ({@link DeviationSmoothing#scaleDeviation}), n_t the spread of
 * whether the source's hands touch ({@link ContactHold.NearContact#spread}), so that a run of
 * re-solved rows blends into the rows around it. The smoothing's re-solve ({@link ContactResolve}),
 * the clip floor's rows near contact and its touching runs ({@link ClipFloor}) re-solve so.
 */
final class BlendedResolve {
    private final Skeleton target;
    private final Supplier<FloorSolves> supplier;
    /** n_t. */
    private final double[] spread;
    private final ForwardKinematics fk;
    private final double[] moved;
    /** Null until the first re-solve. */
    private FloorSolves solves;
    /** The output's positions of the frame before the next re-solve (null: none, the clip's first frame). */
    private double[] previousOutput;

    /**
     * On {@code target}, with the solves {@code solves} (asked for at the first re-solve) and n_t =
     * {@code spread}.
     */
    BlendedResolve(Skeleton target, Supplier<FloorSolves> solves, double[] spread) {
        this.target = target;
        this.supplier = solves;
        this.spread = spread;
        this.fk = new ForwardKinematics(target);
        this.moved = new double[target.channelCount()];
    }

    /**
     * Frame t's {@code row} moved n_t along the geodesic to its re-solved row, the source's positions
     * at t − 1 and t and the transfer's row and positions at t given; tied to the output
     * {@link #follows} last gave. A buffer, overwritten by the next call. Every frame t = 0, 1, …
     * must be passed in order, to this or to {@link #skip}.
     */
    double[] moved(int t, double[] previousSource, double[] source, double[] row, double[] transferRow,
            double[] transferPositions) {
        if (solves == null) {
            solves = supplier.get();
            for (int s = 0; s < t; s++) {
                solves.skip(s);
            }
        }
        double[] resolved = solves.resolved(t, previousSource, source, row, previousOutput, transferRow,
                transferPositions);
        DeviationSmoothing.scaleDeviation(target, resolved, row, spread[t], moved);
        return moved;
    }

    /** Whether frame t is near contact (n_t &gt; 0): a frame a re-solve moves. */
    boolean near(int t) {
        return spread[t] > 0;
    }

    /** Frame t not re-solved. */
    void skip(int t) {
        if (solves != null) {
            solves.skip(t);
        }
    }

    /** The next re-solve is tied to the output {@code row} (null: none, the clip's first frame). */
    void follows(double[] row) {
        previousOutput = row == null ? null : fk.compute(row).positions().clone();
    }
}
