package org.retarget.pipeline;

import org.retarget.dgp.DynDgp;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;

/**
 * The smoothing never makes a frame worse than the transfer (not in the paper). Smoothing blends the
 * correction over neighbouring frames; where the correction turns fast (a joint's rotation jumping
 * between two nearly equivalent solutions) the blend can be a pose that fits no frame. So where a
 * {@link DeviationSmoothing smoothed} frame has a larger intra-frame error Σ π (‖x_a − x_b‖ − δ)²
 * than the angle transfer's frame while the frame as solved has not, it is moved, angle by angle, the
 * least fraction toward the solved frame that brings its error to at most the transfer's (bisection).
 * Frames whose solve is above the transfer's are left as smoothed: moving them to the transfer's pose
 * would be a jump. Measurements: docs/quality.md.
 */
final class TransferFloor {
    private TransferFloor() {
    }

    /**
     * Applies the floor in place to {@code smoothed} (rows of the target), given the frames as solved
     * ({@code solved}), the transfer, the source and the stage's instance {@code dgp}; {@code turn}
     * turns the source positions into the target's world (null: none). Returns how many frames it
     * moved.
     */
    static int apply(double[] smoothed, double[] solved, Motion transfer, Motion source, DynDgp dgp, double[] turn) {
        Frame frame = new Frame(transfer, source, dgp);
        double[] x = new double[3 * source.skeleton().vertexCount()];
        double[] previousX = new double[x.length];
        int replaced = 0;
        for (int t = 0; t < source.frameCount(); t++) {
            System.arraycopy(frame.sourceFk.compute(source.copyFrame(t, frame.sourceRow)).positions(), 0, x, 0, x.length);
            PoseTransfer.turn(turn, x);
            if (frame.floor(t, t == 0 ? x : previousX, x, smoothed, solved)) {
                replaced++;
            }
            double[] swap = previousX;
            previousX = x;
            x = swap;
        }
        return replaced;
    }

    /** One frame's rows, positions and error sums, with the buffers reused from frame to frame. */
    private static final class Frame {
        /** Halvings of the search from the smoothed frame toward the solved one (to 1/256 of the way). */
        private static final int HALVINGS = 8;
        private final Motion transfer;
        private final DynDgp dgp;
        private final int channels;
        private final ForwardKinematics sourceFk;
        private final ForwardKinematics outFk;
        private final ForwardKinematics transferFk;
        private final double[] sourceRow;
        private final double[] from;
        private final double[] to;
        private final double[] transferRow;
        private final double[] row;
        private final double[] sums = new double[3];
        private double[] previous;
        private double[] x;
        private double[] z;

        Frame(Motion transfer, Motion source, DynDgp dgp) {
            this.transfer = transfer;
            this.dgp = dgp;
            this.channels = transfer.skeleton().channelCount();
            this.sourceFk = new ForwardKinematics(source.skeleton());
            this.outFk = new ForwardKinematics(transfer.skeleton());
            this.transferFk = new ForwardKinematics(transfer.skeleton());
            this.sourceRow = new double[source.skeleton().channelCount()];
            this.from = new double[channels];
            this.to = new double[channels];
            this.transferRow = new double[channels];
            this.row = new double[channels];
        }

        /**
         * Frame t of {@code smoothed}, if its error is above the transfer's and the solved frame's is
         * not, moved the least toward the solved frame (angle by angle) that brings it to at most the
         * transfer's; whether it moved.
         */
        boolean floor(int t, double[] previousSource, double[] source, double[] smoothed, double[] solved) {
            this.previous = previousSource;
            this.x = source;
            this.z = transferFk.compute(transfer.copyFrame(t, transferRow)).positions();
            System.arraycopy(smoothed, t * channels, from, 0, channels);
            double limit = error(from, from, 0);
            double transferError = sums[2];
            if (limit <= transferError) {
                return false;
            }
            System.arraycopy(solved, t * channels, to, 0, channels);
            if (error(from, to, 1) > transferError) {
                // the solve itself is above the transfer here: not the smoothing's doing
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
            dgp.pairSums(previous, x, outFk.compute(row).positions(), z, sums);
            return sums[1];
        }
    }
}
