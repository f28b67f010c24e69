package org.retarget.pipeline;

import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The smoothing never makes a frame worse than the transfer (not in the paper). Smoothing blends the
 * correction over neighbouring frames; where the correction turns fast (a joint's rotation jumping
 * between two nearly equivalent solutions) the blend can be a pose that fits no frame. So where a
 * {@link DeviationSmoothing smoothed} frame has a larger intra-frame error Σ π (‖x_a − x_b‖ − δ)²
 * than the angle transfer's frame while the frame as solved has not, it is moved, angle by angle, the
 * least fraction toward the solved frame that brings its error to at most the transfer's (bisection).
 * Frames whose solve is above the transfer's are left as smoothed: moving them to the transfer's pose
 * would be a jump. The world-held joints ({@link EditReach}) are not interpolated: at every row tried
 * their angles are derived again from the transfer's world rotations ({@link WorldHeldAngles}).
 * Measurements: docs/quality.md.
 */
final class TransferFloor {
    /** Halvings of the search from the smoothed frame toward the solved one (to 1/256 of the way). */
    private static final int HALVINGS = 8;
    private final DynDgp dgp;
    /** Fed every frame's figures at its final row; null: none. */
    private final RunFigures figures;
    private final int channels;
    private final ForwardKinematics outFk;
    private final double[] from;
    private final double[] to;
    private final double[] row;
    private final double[] sums = new double[3];
    /** {@link DynDgp#pairSums}' buffers, made when first needed (a frame without the solve's terms). */
    private DynDgp.PairBuffers pairBuffers;
    /** The world-held joints' angles (null: none), from the transfer's rows. */
    private final WorldHeldAngles worldHeld;
    private final Motion transfer;
    private final double[] transferRow;
    private double[] previous;
    private double[] x;
    private double[] z;
    /** The frame's intra-frame terms as the solve built them; null: {@link DynDgp#pairSums} rebuilds them. */
    private FrameInstance terms;
    private int next;
    /** The frame being floored. */
    private int frame;
    /** Whether the last {@link #error} was at the row the frame keeps. */
    private boolean atFinalRow;

    /**
     * The floor on {@code target} (the transfer's skeleton) of the stage's instance {@code dgp}.
     * {@code figures} (null: none) is fed each frame's sums and positions at the row the floor
     * leaves, so that a run whose last stage is floored needs no second pass for its figures
     * ({@link RunFigures}: {@code dgp} must then be the one-stage instance and the transfer the
     * run's baseline). {@code worldHeld} (null: none) derives the world-held joints' angles of every
     * row tried from {@code transfer}'s.
     */
    TransferFloor(Skeleton target, DynDgp dgp, RunFigures figures, WorldHeldAngles worldHeld, Motion transfer) {
        this.worldHeld = worldHeld;
        this.transfer = transfer;
        this.transferRow = new double[target.channelCount()];
        this.dgp = dgp;
        this.figures = figures;
        this.channels = target.channelCount();
        this.outFk = new ForwardKinematics(target);
        this.from = new double[channels];
        this.to = new double[channels];
        this.row = new double[channels];
    }

    /**
     * Applies the floor in place to frame {@code t} of {@code smoothed} (t = 0, 1, … in order),
     * given the frames as solved ({@code solved}, rows of the same size), the source's positions at
     * t − 1 and t ({@code previousSource}, {@code source}; in the target's world; at t = 0 the same)
     * and the transfer's at t; whether it moved. {@code terms} (null: none) are the frame's
     * intra-frame terms from {@link DynDgp#nextFrame}(previousSource, source, …) (or
     * {@link DynDgp#firstFrame}(source) at t = 0): their targets and priorities are then not
     * rebuilt, and the transfer's sums are taken once for the frame.
     */
    boolean floor(int t, double[] smoothed, double[] solved, double[] previousSource, double[] source,
            double[] transferPositions, FrameInstance terms) {
        if (t != next) {
            throw new IllegalStateException("frame " + t + " out of order, expected " + next);
        }
        next++;
        this.frame = t;
        this.previous = previousSource;
        this.x = source;
        this.z = transferPositions;
        this.terms = terms;
        if (terms != null) {
            // the same sums as pairSums gives, in the same order: bit for bit
            sums[0] = DynDgp.weightedTargetSquares(terms);
            sums[2] = DynDgp.weightedSquaredErrors(terms, transferPositions);
        }
        boolean moved = floorFrame(t, smoothed, solved);
        if (figures != null) {
            if (!atFinalRow) {
                error(from, from, 0);
            }
            figures.add(t, sums[0], sums[1], sums[2], x, outFk.positions(), z);
        }
        return moved;
    }

    /**
     * Frame t of {@code smoothed}, if its error is above the transfer's and the solved frame's is
     * not, moved the least toward the solved frame (angle by angle) that brings it to at most the
     * transfer's; whether it moved.
     */
    private boolean floorFrame(int t, double[] smoothed, double[] solved) {
        System.arraycopy(smoothed, t * channels, from, 0, channels);
        if (worldHeld != null) {
            transfer.copyFrame(t, transferRow);
        }
        double limit = error(from, from, 0);
        double transferError = sums[2];
        atFinalRow = true;
        if (limit <= transferError) {
            return false;
        }
        System.arraycopy(solved, t * channels, to, 0, channels);
        if (error(from, to, 1) > transferError) {
            // the solve itself is above the transfer here: not the smoothing's doing
            atFinalRow = false;
            return false;
        }
        double lo = 0;
        double hi = 1;
        for (int k = 0; k < HALVINGS; k++) {
            double mid = 0.5 * (lo + hi);
            if (error(from, to, mid) <= transferError) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        error(from, to, hi);
        System.arraycopy(row, 0, smoothed, t * channels, channels);
        return true;
    }

    /** Σ π (d − δ)² at the row from + s (to − from), left in {@link #row}; the transfer's in sums[2]. */
    private double error(double[] a, double[] b, double s) {
        for (int c = 0; c < channels; c++) {
            row[c] = a[c] + s * (b[c] - a[c]);
        }
        // the solved row (s = 1) has its world-held joints' angles, not the chest held from the smoothed row
        if (worldHeld != null && s != 0 && (s != 1 || worldHeld.holdsChest())) {
            worldHeld.write(row, transferRow, frame, 0);
        }
        double[] y = outFk.compute(row).positions();
        if (terms != null) {
            sums[1] = DynDgp.weightedSquaredErrors(terms, y);
        } else {
            if (pairBuffers == null) {
                pairBuffers = dgp.pairBuffers();
            }
            dgp.pairSums(previous, x, y, z, sums, pairBuffers);
        }
        return sums[1];
    }
}
