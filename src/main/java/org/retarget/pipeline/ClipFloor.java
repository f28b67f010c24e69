package org.retarget.pipeline;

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
 * frame t moves by a_t (1 − h_t (1 − λ)) instead, λ ∈ [0, 1] the least (bisection) whose clip is at
 * most the transfer's: the frames without contact move all the way first, those where the hands
 * touch only as far as the clip's residual needs (λ = 1 is the move above). A λ &lt; 1 is kept only
 * where the contact pairs end closer to the source's distances than at λ = 1
 * ({@link ContactHold.ContactFrames#error}, weighted by h_t). A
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
     * none); {@code contact} the clip's contact fractions h_t ({@link ContactHold#frames}; null:
     * none), whose frames move by a_t (1 − h_t (1 − λ)) for the least λ that floors the clip, where
     * that keeps the contacts better than λ = 1 (class comment).
     * Returns how many frames moved (0 when the clip is at most the transfer's).
     */
    static int apply(double[] out, Motion transfer, Motion source, DynDgp dgp, double[] turn,
            WorldHeldAngles worldHeld, ContactHold.ContactFrames contact) {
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
        double lambda = 1;
        double[] h = eased ? contact.fraction() : null;
        if (eased) {
            // the least λ whose clip is at most the transfer's: frames without contact fully moved first
            double lo = 0;
            if (floor.clipError(0, move, h, error, sourcePositions, out, transferRows) <= clipTransferError) {
                lambda = 0;
            } else {
                for (int k = 0; k < HALVINGS; k++) {
                    double mid = 0.5 * (lo + lambda);
                    if (floor.clipError(mid, move, h, error, sourcePositions, out, transferRows)
                            <= clipTransferError) {
                        lambda = mid;
                    } else {
                        lo = mid;
                    }
                }
            }
        }
        if (lambda < 1 && floor.contactError(lambda, move, contact, sourcePositions, out, transferRows)
                >= floor.contactError(1, move, contact, sourcePositions, out, transferRows)) {
            // the frames near contact keep their contacts better moved all the way
            lambda = 1;
        }
        int count = 0;
        for (int t = 0; t < frames; t++) {
            double a = h != null ? eased(move[t], h[t], lambda) : move[t];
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

    /** a (1 − h (1 − λ)): the fraction of a frame with contact fraction h at λ. */
    private static double eased(double a, double h, double lambda) {
        return a * (1 - h * (1 - lambda));
    }

    /** Σ_t h_t E_t of the frames near contact moved by a_t (1 − h_t (1 − λ)), E_t their {@link ContactHold.ContactFrames#error}. */
    private double contactError(double lambda, double[] move, ContactHold.ContactFrames contact, double[][] sourcePositions,
            double[] out, double[] transferRows) {
        double[] h = contact.fraction();
        double sum = 0;
        for (int t = 0; t < move.length; t++) {
            if (h[t] > 0) {
                frame(t, sourcePositions[Math.max(0, t - 1)], sourcePositions[t], out, transferRows);
                errorAt(eased(move[t], h[t], lambda));
                sum += h[t] * contact.error(x, outFk.positions());
            }
        }
        return sum;
    }

    /**
     * The clip's error with every frame t moved by a_t (1 − h_t (1 − λ)); {@code error} holds each
     * frame's error at a_t (a frame with h_t = 0 is not moved again).
     */
    private double clipError(double lambda, double[] move, double[] contact, double[] error, double[][] sourcePositions,
            double[] out, double[] transferRows) {
        double sum = 0;
        for (int t = 0; t < move.length; t++) {
            if (move[t] <= 0 || contact[t] <= 0) {
                sum += error[t];
                continue;
            }
            frame(t, sourcePositions[Math.max(0, t - 1)], sourcePositions[t], out, transferRows);
            sum += errorAt(eased(move[t], contact[t], lambda));
        }
        return sum;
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
        dgp.pairSums(previous, x, outFk.compute(moved).positions(), z, sums);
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
