package org.retarget.pipeline;

import java.util.function.Supplier;
import org.retarget.dgp.DynDgp;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;

/**
 * A clip is never worse than the angle transfer ({@link DgpSettings#clipFloor()}; not in the
 * paper): where the clip's intra-frame error Σ_t Σ π (‖x_a − x_b‖ − δ)² is above the transfer's —
 * its residual is — every frame whose error is above the transfer frame's is moved toward the
 * transfer, each joint's rotation along the geodesic to the transfer's
 * ({@link DeviationSmoothing#scaleDeviation}), by a fraction that changes smoothly over time:
 * <ul>
 * <li>α_t, a fraction that brings frame t to at most the transfer's error, found by bisection from
 *     the solved frame (0 for a frame already there; the error need not be monotone along the way);</li>
 * <li>ᾱ, the maximum of α over ±{@value #WINDOW} frames blurred by a Gaussian of σ = {@value #WINDOW}/2
 *     frames, so the move ramps in and out instead of jumping;</li>
 * <li>frame t moved by a_t = max(α_t, ᾱ_t), or, where that pose is above the transfer's error (the
 *     error is not monotone along the way), by the largest fraction between α_t and a_t that is not.</li>
 * </ul>
 * So no frame ends above the transfer's error (to the rounding of a full move, whose rotations come
 * back through Euler angles), and the clip's residual is at most the transfer's. Near the source's
 * hand contacts (the contact fraction h_t of {@link ContactHold#frames}, with the contact pairs)
 * frame t moves by a_t (1 − h_t (1 − λ_t)) instead, so the frames without contact move all the way
 * and those where the hands touch only as far as the clip's residual needs (λ_t = 1 is the move
 * above). Of three choices of λ_t whose clip is at most the transfer's, the one whose contact pairs
 * end closest to the source's distances (Σ_t h_t E_t, E_t = {@link ContactHold.ContactFrames#error})
 * is kept: λ_t = 1; the least uniform λ (bisection); and the per-frame choice of {@link #perFrame},
 * which trades each frame's contact error against its residual by one multiplier μ. A
 * clip already at most the transfer's is left as it is: frames above the transfer within a clip below
 * it stay, as moving them would jump where the clip needs no floor (docs/quality.md). The
 * world-held joints ({@link EditReach}) are not moved along their own geodesic: at every fraction
 * their angles are derived again from the transfer's world rotations ({@link WorldHeldAngles}).
 */
final class ClipFloor {
    /** The half-width, in frames, of the envelope of the fractions. */
    static final int WINDOW = 4;
    /** Halvings of every bisection (to 1/256 of the way). */
    private static final int HALVINGS = 8;

    private final Motion transfer;
    private final DynDgp dgp;
    private final int channels;
    private final ForwardKinematics outFk;
    private final ForwardKinematics transferFk;
    private final double[] transferRow;
    private final double[] from;
    private final double[] to;
    private final double[] moved;
    private final double[] sums = new double[3];
    private final DynDgp.PairBuffers pairBuffers;
    private double[] previous;
    private double[] x;
    private double[] z;
    private double transferError;
    /** The frame {@link #frame} set. */
    private int frame;
    /** Null: no world-held joint. */
    private final WorldHeldAngles worldHeld;

    private ClipFloor(Motion transfer, DynDgp dgp, WorldHeldAngles worldHeld) {
        this.worldHeld = worldHeld;
        this.transfer = transfer;
        this.dgp = dgp;
        this.pairBuffers = dgp.pairBuffers();
        this.channels = transfer.skeleton().channelCount();
        this.outFk = new ForwardKinematics(transfer.skeleton());
        this.transferFk = new ForwardKinematics(transfer.skeleton());
        this.transferRow = new double[channels];
        this.from = new double[channels];
        this.to = new double[channels];
        this.moved = new double[channels];
    }

    /**
     * Applies the floor in place to {@code out} (rows of the target) against {@code transfer}, with
     * the source and the stage's instance {@code dgp}; {@code turn} turns the source positions into
     * the target's world (null: none); {@code worldHeld} derives the world-held joints' angles (null:
     * none); {@code contactFrames} gives the clip's contact fractions h_t ({@link ContactHold#frames};
     * null: none; asked for only when the clip is above the transfer's), whose frames move by a_t (1 − h_t (1 − λ)) for the least λ that floors the clip, where
     * that keeps the contacts better than λ = 1 (class comment).
     * Returns how many frames moved (0 when the clip is at most the transfer's).
     */
    static int apply(double[] out, Motion transfer, Motion source, DynDgp dgp, double[] turn,
            WorldHeldAngles worldHeld, Supplier<ContactHold.ContactFrames> contactFrames) {
        int frames = source.frameCount();
        ForwardKinematics sourceFk = new ForwardKinematics(source.skeleton());
        double[] sourceRow = new double[source.skeleton().channelCount()];
        double[][] sourcePositions = new double[frames][];
        for (int t = 0; t < frames; t++) {
            sourcePositions[t] = sourceFk.compute(source.copyFrame(t, sourceRow)).positions().clone();
            PoseTransfer.turn(turn, sourcePositions[t]);
        }
        ClipFloor floor = new ClipFloor(transfer, dgp, worldHeld);
        double[] transferRows = transfer.values();
        double clipError = 0;
        double clipTransferError = 0;
        double[] alpha = new double[frames];
        double[] error = new double[frames];
        for (int t = 0; t < frames; t++) {
            floor.frame(t, sourcePositions[Math.max(0, t - 1)], sourcePositions[t], out, transferRows);
            double e = floor.errorAt(0);
            error[t] = e;
            clipError += e;
            clipTransferError += floor.transferError;
            alpha[t] = e <= floor.transferError ? 0 : floor.boundary(0, 1, false);
        }
        if (clipError <= clipTransferError) {
            return 0;
        }
        ContactHold.ContactFrames contact = contactFrames != null ? contactFrames.get() : null;
        double[] envelope = blurredMaximum(alpha);
        double[] move = new double[frames];
        boolean eased = false;
        for (int t = 0; t < frames; t++) {
            double a = Math.min(1, Math.max(alpha[t], envelope[t]));
            if (a <= 0) {
                continue;
            }
            floor.frame(t, sourcePositions[Math.max(0, t - 1)], sourcePositions[t], out, transferRows);
            if (a > alpha[t] && floor.errorAt(a) > floor.transferError) {
                a = floor.boundary(alpha[t], a, true);
            }
            move[t] = a;
            error[t] = floor.errorAt(a);
            eased |= contact != null && contact.fraction()[t] > 0;
        }
        double[] lambda = eased ? floor.easing(move, contact, error, clipTransferError, sourcePositions, out, transferRows)
                : null;
        double[] h = eased ? contact.fraction() : null;
        int count = 0;
        for (int t = 0; t < frames; t++) {
            double a = lambda != null ? eased(move[t], h[t], lambda[t]) : move[t];
            if (a <= 0) {
                continue;
            }
            floor.frame(t, sourcePositions[Math.max(0, t - 1)], sourcePositions[t], out, transferRows);
            floor.errorAt(a);
            System.arraycopy(floor.moved, 0, out, t * floor.channels, floor.channels);
            count++;
        }
        return count;
    }

    /**
     * λ_t per frame (class comment): of λ = 1 everywhere, the least uniform λ that floors the clip and
     * the per-frame choice ({@link #perFrame}), the one whose clip is at most the transfer's
     * ({@code budget}) with the contact pairs closest to the source's; null for λ = 1 everywhere.
     */
    private double[] easing(double[] move, ContactHold.ContactFrames contact, double[] error, double budget,
            double[][] sourcePositions, double[] out, double[] transferRows) {
        int frames = move.length;
        double[] best = null;
        double[] sums = totals(uniform(frames, 1), move, contact, error, sourcePositions, out, transferRows);
        double bestContact = sums[1];
        // the least uniform λ: frames without contact fully moved first
        double lo = 0;
        double hi = 1;
        if (totals(uniform(frames, 0), move, contact, error, sourcePositions, out, transferRows)[0] <= budget) {
            hi = 0;
        } else {
            for (int k = 0; k < HALVINGS; k++) {
                double mid = 0.5 * (lo + hi);
                if (totals(uniform(frames, mid), move, contact, error, sourcePositions, out, transferRows)[0] <= budget) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
        }
        double[] candidate = uniform(frames, hi);
        sums = totals(candidate, move, contact, error, sourcePositions, out, transferRows);
        if (sums[0] <= budget && sums[1] < bestContact) {
            best = candidate;
            bestContact = sums[1];
        }
        candidate = perFrame(move, contact, error, budget, sourcePositions, out, transferRows);
        if (candidate != null) {
            sums = totals(candidate, move, contact, error, sourcePositions, out, transferRows);
            if (sums[0] <= budget && sums[1] < bestContact) {
                best = candidate;
            }
        }
        return best;
    }

    /** Grid of λ tried per frame by {@link #perFrame}. */
    private static final int GRID = 4;

    /**
     * The per-frame choice: on a grid of λ (0, ¼, …, 1) each frame near contact takes the λ that
     * minimises h_t E_t(λ) + μ e_t(λ) (E_t the contact pairs' error, e_t the frame's error), the choice
     * blurred over time by a Gaussian of σ = {@value #WINDOW}/2 frames, and μ the least (bisection on
     * a log scale) whose blurred choice floors the clip; then every λ_t scaled by the least common
     * factor that still floors it (the blur leaves slack). Null where no μ tried floors the clip.
     */
    private double[] perFrame(double[] move, ContactHold.ContactFrames contact, double[] error, double budget,
            double[][] sourcePositions, double[] out, double[] transferRows) {
        int frames = move.length;
        double[] h = contact.fraction();
        double[][] e = new double[frames][];
        double[][] c = new double[frames][];
        double residualRange = 0;
        double contactRange = 0;
        for (int t = 0; t < frames; t++) {
            if (move[t] <= 0 || h[t] <= 0) {
                continue;
            }
            e[t] = new double[GRID + 1];
            c[t] = new double[GRID + 1];
            frame(t, sourcePositions[Math.max(0, t - 1)], sourcePositions[t], out, transferRows);
            for (int j = 0; j <= GRID; j++) {
                e[t][j] = errorAt(eased(move[t], h[t], j / (double) GRID));
                c[t][j] = h[t] * contact.error(x, outFk.positions());
            }
            residualRange += Math.abs(e[t][0] - e[t][GRID]);
            contactRange += Math.abs(c[t][0] - c[t][GRID]);
        }
        if (!(residualRange > 0) || !(contactRange > 0)) {
            return null;
        }
        double scale = contactRange / residualRange;
        // μ = scale · 2^k: from the contacts' side (k low) to the residual's (k high)
        double lo = -24;
        double hi = 24;
        double[] top = choice(scale * Math.pow(2, hi), e, c);
        if (totals(top, move, contact, error, sourcePositions, out, transferRows)[0] > budget) {
            return null;
        }
        double[] feasible = top;
        for (int k = 0; k < 2 * HALVINGS; k++) {
            double mid = 0.5 * (lo + hi);
            double[] lambda = choice(scale * Math.pow(2, mid), e, c);
            if (totals(lambda, move, contact, error, sourcePositions, out, transferRows)[0] <= budget) {
                hi = mid;
                feasible = lambda;
            } else {
                lo = mid;
            }
        }
        // the blur leaves slack: every λ_t scaled by the least common factor that still floors the clip
        double keep = 1;
        double drop = 0;
        for (int k = 0; k < HALVINGS; k++) {
            double mid = 0.5 * (keep + drop);
            double[] lowered = feasible.clone();
            for (int t = 0; t < frames; t++) {
                lowered[t] *= mid;
            }
            if (totals(lowered, move, contact, error, sourcePositions, out, transferRows)[0] <= budget) {
                keep = mid;
            } else {
                drop = mid;
            }
        }
        for (int t = 0; t < frames; t++) {
            feasible[t] *= keep;
        }
        return feasible;
    }

    /** Per frame the grid λ minimising c + μ e (1 where a frame has no grid), blurred over time. */
    private static double[] choice(double mu, double[][] e, double[][] c) {
        int frames = e.length;
        double[] lambda = new double[frames];
        for (int t = 0; t < frames; t++) {
            if (e[t] == null) {
                lambda[t] = 1;
                continue;
            }
            int best = GRID;
            for (int j = 0; j < GRID; j++) {
                if (c[t][j] + mu * e[t][j] < c[t][best] + mu * e[t][best]) {
                    best = j;
                }
            }
            lambda[t] = best / (double) GRID;
        }
        return blurredMaximum(lambda, 0, WINDOW / 2.0);
    }

    private static double[] uniform(int frames, double lambda) {
        double[] l = new double[frames];
        java.util.Arrays.fill(l, lambda);
        return l;
    }

    /**
     * The clip's error and its contact pairs' Σ_t h_t E_t with every frame t moved by
     * a_t (1 − h_t (1 − λ_t)); {@code error} holds each frame's error at a_t (a frame with h_t = 0 is
     * not moved again).
     */
    private double[] totals(double[] lambda, double[] move, ContactHold.ContactFrames contact, double[] error,
            double[][] sourcePositions, double[] out, double[] transferRows) {
        double[] h = contact.fraction();
        double clip = 0;
        double contacts = 0;
        for (int t = 0; t < move.length; t++) {
            if (h[t] <= 0) {
                clip += error[t];
                continue;
            }
            frame(t, sourcePositions[Math.max(0, t - 1)], sourcePositions[t], out, transferRows);
            clip += errorAt(eased(move[t], h[t], lambda[t]));
            contacts += h[t] * contact.error(x, outFk.positions());
        }
        return new double[] {clip, contacts};
    }

    /** a (1 − h (1 − λ)): the fraction of a frame with contact fraction h at λ. */
    private static double eased(double a, double h, double lambda) {
        return a * (1 - h * (1 - lambda));
    }

    /** The maximum of {@code alpha} over ±{@value #WINDOW} frames, blurred by a Gaussian of σ = {@value #WINDOW}/2. */
    static double[] blurredMaximum(double[] alpha) {
        return blurredMaximum(alpha, WINDOW);
    }

    /** The maximum of {@code alpha} over ±{@code window} frames, blurred by a Gaussian of σ = window/2. */
    static double[] blurredMaximum(double[] alpha, int window) {
        return blurredMaximum(alpha, window, window / 2.0);
    }

    /**
     * The maximum of {@code alpha} over ±{@code window} frames, blurred by a Gaussian of σ =
     * {@code sigma} over ±⌈3σ⌉ frames.
     */
    static double[] blurredMaximum(double[] alpha, int window, double sigma) {
        int frames = alpha.length;
        double[] envelope = new double[frames];
        for (int t = 0; t < frames; t++) {
            for (int s = Math.max(0, t - window); s <= Math.min(frames - 1, t + window); s++) {
                envelope[t] = Math.max(envelope[t], alpha[s]);
            }
        }
        int radius = (int) Math.ceil(3 * sigma);
        double[] blurred = new double[frames];
        for (int t = 0; t < frames; t++) {
            double sum = 0;
            double weight = 0;
            for (int s = Math.max(0, t - radius); s <= Math.min(frames - 1, t + radius); s++) {
                double w = sigma > 0 ? Math.exp(-0.5 * (s - t) * (s - t) / (sigma * sigma)) : 1;
                sum += w * envelope[s];
                weight += w;
            }
            blurred[t] = sum / weight;
        }
        return blurred;
    }

    /** Frame t of {@code out} and of the transfer for {@link #errorAt}. */
    private void frame(int t, double[] previousSource, double[] source, double[] out, double[] transferRows) {
        frame = t;
        previous = previousSource;
        x = source;
        z = transferFk.compute(transfer.copyFrame(t, transferRow)).positions();
        System.arraycopy(out, t * channels, from, 0, channels);
        System.arraycopy(transferRows, t * channels, to, 0, channels);
    }

    /**
     * Σ π (d − δ)² of the frame moved the fraction {@code a} toward the transfer, left in
     * {@link #moved}; the transfer frame's in {@link #transferError}.
     */
    private double errorAt(double a) {
        if (a == 0) {
            System.arraycopy(from, 0, moved, 0, channels);
        } else {
            DeviationSmoothing.scaleDeviation(transfer.skeleton(), from, to, 1 - a, moved);
            if (worldHeld != null) {
                worldHeld.write(moved, transferRow, frame, a);
            }
        }
        dgp.pairSums(previous, x, outFk.compute(moved).positions(), z, sums, pairBuffers);
        transferError = sums[2];
        return sums[1];
    }

    /**
     * Bisection between {@code lo} and {@code hi}: {@code upward}, lo is at most the transfer's error
     * and hi above it, and the result is the highest fraction found at most it; else lo is above and
     * hi at most, and the result is the lowest found at most it.
     */
    private double boundary(double lo, double hi, boolean upward) {
        for (int k = 0; k < HALVINGS; k++) {
            double mid = 0.5 * (lo + hi);
            if ((errorAt(mid) <= transferError) == upward) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return upward ? lo : hi;
    }
}
