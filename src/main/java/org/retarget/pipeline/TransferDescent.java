package org.retarget.pipeline;

import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;

/**
 * The transfer's frame improved on the paper's instance (not in the paper): the solve of frame t's
 * intra-frame terms (δ = τ̂/τ · d, the path priorities; no inter-frame, contact or feet terms) plus
 * the stage's posture terms, which pull each free vertex toward its transfer position, from the
 * transfer's angles over the joints the stage frees ({@link FrameSolver}, with its pinned joints).
 * At the start the posture terms are 0, and SPG returns the best point it met, so the frame's error
 * Σπ(d − δ)² is at most the transfer frame's; the posture terms keep the improved frames near the
 * transfer's, which changes smoothly over time. The clip floor ({@link ClipFloor}) moves frames toward
 * it instead of toward the transfer.
 */
final class TransferDescent {
    private final FrameSolver solver;
    private final DynDgp dgp;
    /** Null: none. */
    private final PostureTerms posture;
    private final int[] columns;
    private final double[] theta0;
    private static final int[] NO_VERTEX = new int[0];
    private static final double[] NOTHING = new double[0];

    /** With the stage's instance {@code dgp}, a solver of its own and the stage's posture terms (null: none). */
    TransferDescent(FrameSolver solver, DynDgp dgp, PostureTerms posture) {
        this.solver = solver;
        this.dgp = dgp;
        this.posture = posture;
        this.columns = solver.columns();
        this.theta0 = new double[columns.length];
    }

    /**
     * Frame t's row: the transfer's {@code transferRow} with the free angles solved, on the terms from
     * the source positions at t − 1 and t ({@code previousSource}, {@code source}; the same at t = 0);
     * {@code transferPositions} are the transfer's positions of the frame.
     */
    double[] row(int t, double[] previousSource, double[] source, double[] transferRow, double[] transferPositions) {
        FrameInstance all = t == 0 ? dgp.firstFrame(source)
                : dgp.nextFrame(previousSource, source, transferPositions, transferPositions);
        FrameInstance terms = new FrameInstance(all.pairA(), all.pairB(), all.pairTarget(), all.pairPriority(),
                NO_VERTEX, NOTHING, NOTHING, NOTHING);
        if (posture != null) {
            terms = posture.addTo(terms, transferPositions);
        }
        for (int j = 0; j < columns.length; j++) {
            theta0[j] = transferRow[columns[j]];
        }
        solver.resetSpectralStep();
        solver.prepare(transferRow, theta0);
        double[] theta = solver.solve(t, terms, transferRow, transferPositions, theta0, true).theta();
        double[] row = transferRow.clone();
        for (int j = 0; j < columns.length; j++) {
            double reference = transferRow[columns[j]];
            row[columns[j]] = reference + Angles.wrap(theta[j] - reference);
        }
        return row;
    }
}
