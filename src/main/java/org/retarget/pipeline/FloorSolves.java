package org.retarget.pipeline;

import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;

/**
 * The clip floor's own solves of a frame ({@link ClipFloor}; not in the paper), by the stage's
 * {@link FrameSolver} over the joints the stage frees, with the stage's posture terms (which pull each
 * free vertex toward its transfer position):
 * <ul>
 * <li>{@link #improved}: the transfer's frame improved on the paper's distances — frame t's
 *     intra-frame terms of the solve's instance (δ = τ̂/τ · d, the path priorities with the solve's
 *     horizon; no inter-frame, contact or feet terms) and the posture terms, from the transfer's
 *     angles. The posture terms are 0 there and SPG returns the best point it met, so the frame's
 *     error Σπ(d − δ)² on those terms is at most the transfer frame's ({@link ClipFloor} checks it
 *     on the paper's unbounded priorities and halves the move until it holds); the posture
 *     terms keep the improved frames near the transfer's, which changes smoothly over time.</li>
 * <li>{@link #kept}: the transfer's frame improved as by {@link #improved} with the contact pairs
 *     ({@link ContactTerms}, frames in order) added: near contact a row that keeps the source's hands
 *     together at about the improved frame's error (the paper's δ alone asks them apart); away from
 *     contact the improved frame's terms.</li>
 * <li>{@link #resolved}: a row re-solved on the stage's own terms but the feet's — the intra-frame
 *     terms with the inter-frame terms tied to the previous frame's output, the contact pairs
 *     ({@link ContactTerms}, frames in order) and the posture terms — from the row itself: the descent
 *     the solve stopped goes on where the hands touch.</li>
 * </ul>
 * Each kind has its solver: with {@link DgpSettings#carrySpectralStep()} a solve starts from the
 * spectral step its kind's last one ended with (the frames come in order; the first from SPG2's own).
 */
final class FloorSolves {
    /**
     * The improved targets' and the kept rows' solves stop at this multiple of the stage's
     * step-decrease tolerance: a target needs no more than to be below the transfer's error (or, for
     * a kept row, its contacts) and near the transfer's pose.
     */
    static final double IMPROVED_STOP_FACTOR = 3;

    private final FrameSolver resolving;
    private final FrameSolver improving;
    private final FrameSolver keeping;
    private final DynDgp dgp;
    /** Null: none. */
    private final PostureTerms posture;
    /** Null: none. */
    private final ContactTerms contacts;
    /** The contact pairs of {@link #kept} (another instance: its frames come in their own order); null: none. */
    private final ContactTerms targetContacts;
    private final int[] columns;
    private final double[] theta0;
    /** Where the solves' work is counted, frame by frame (the run's). */
    private final FrameLog log;
    /** How many frames {@link #resolved} re-solved. */
    private int resolvedFrames;

    /**
     * With the stage's instance {@code dgp} (its inter-frame weight), a solver of its own for each kind
     * of solve ({@code resolving}: the stage's stop; {@code improving} and {@code keeping}: the stage's
     * step-decrease tolerance times {@link #IMPROVED_STOP_FACTOR}), the stage's posture terms and two
     * fresh instances of its contact pairs, for {@link #resolved} and for {@link #kept} (each null:
     * none); each solve's iterations and evaluations are added to its
     * frame's in {@code log} ({@link FrameLog#floorSolved}).
     */
    FloorSolves(FrameSolver resolving, FrameSolver improving, FrameSolver keeping, DynDgp dgp, PostureTerms posture,
            ContactTerms contacts, ContactTerms targetContacts, FrameLog log) {
        this.log = log;
        this.resolving = resolving;
        this.improving = improving;
        this.keeping = keeping;
        this.targetContacts = targetContacts;
        this.dgp = dgp;
        this.posture = posture;
        this.contacts = contacts;
        this.columns = resolving.columns();
        this.theta0 = new double[columns.length];
    }

    /** Whether {@link #resolved} and {@link #kept} have contact pairs to keep. */
    boolean hasContacts() {
        return contacts != null;
    }

    /**
     * Frame t's transfer row {@code transferRow} with the free angles improved, on the intra-frame
     * terms from the source positions at t − 1 and t ({@code previousSource}, {@code source}; the same
     * at t = 0); {@code transferPositions} are the transfer's positions of the frame.
     */
    double[] improved(int t, double[] previousSource, double[] source, double[] transferRow, double[] transferPositions) {
        return solve(improving, t, dgp.intraFrame(previousSource, source), transferRow, transferRow, transferPositions);
    }

    /**
     * Frame t's {@code row} re-solved (class comment), the inter-frame terms tied to
     * {@code previousOutput} (the output's positions at t − 1; null at t = 0: none). Every frame t =
     * 0, 1, … must be passed in order, to this or to {@link #skip}, for the contact pairs' envelope.
     */
    double[] resolved(int t, double[] previousSource, double[] source, double[] row, double[] previousOutput,
            double[] transferRow, double[] transferPositions) {
        resolvedFrames++;
        FrameInstance terms = previousOutput == null ? dgp.firstFrame(source)
                : dgp.nextFrame(previousSource, source, previousOutput, transferPositions);
        return solve(resolving, t, contacts.applyTo(terms, t), row, transferRow, transferPositions);
    }

    /** How many frames {@link #resolved} re-solved so far. */
    int resolvedFrames() {
        return resolvedFrames;
    }

    /** Frame t not re-solved: the contact pairs' envelope moves on. */
    void skip(int t) {
        contacts.skip(t);
    }

    /**
     * Frame t's transfer row improved on the paper's intra-frame terms with the contact pairs (as
     * {@link #improved}, the contact pairs' priorities and targets of frame t added). Every frame t =
     * 0, 1, … must be passed in order, to this or to {@link #skipKept}.
     */
    double[] kept(int t, double[] previousSource, double[] source, double[] transferRow, double[] transferPositions) {
        return solve(keeping, t, targetContacts.applyTo(dgp.intraFrame(previousSource, source), t), transferRow,
                transferRow, transferPositions);
    }

    /** Frame t without a {@link #kept} row: the envelope of its contact pairs moves on. */
    void skipKept(int t) {
        targetContacts.skip(t);
    }

    private double[] solve(FrameSolver solver, int t, FrameInstance terms, double[] start, double[] transferRow,
            double[] transferPositions) {
        if (posture != null) {
            terms = posture.addTo(terms, transferPositions);
        }
        for (int j = 0; j < columns.length; j++) {
            theta0[j] = start[columns[j]];
        }
        solver.prepare(transferRow, theta0);
        FrameSolver.Solution solution = solver.solve(t, terms, transferRow, transferPositions, theta0, true);
        log.floorSolved(t, solution.iterations(), solution.evaluations());
        double[] theta = solution.theta();
        double[] out = start.clone();
        for (int j = 0; j < columns.length; j++) {
            double reference = transferRow[columns[j]];
            out[columns[j]] = reference + Angles.wrap(theta[j] - reference);
        }
        return out;
    }
}
