package org.retarget.pipeline;

import org.retarget.dgp.DynDgp;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The figures of a run, measured in one pass over the written output against the one-stage
 * instance from the source to the final target (whatever the number of stages and the smoothing):
 * per frame and pooled, the relative residual ({@link DynDgp#relativeResidual}) of the output and of
 * the transfer over the intra-frame pairs, the largest bone-length error, and the mean accelerations
 * of source, output and transfer over the mapped vertices (on one tree: all), the source's in units
 * of the target (times {@link Correspondence#sizeRatio()}; 1 on one tree).
 */
final class RunFigures {
    private final Skeleton target;
    private final FrameLog log;
    private final Acceleration source;
    private final Acceleration output;
    private final Acceleration transfer;
    private double numerator;
    private double transferNumerator;
    private double denominator;
    private double boneError;

    private RunFigures(Correspondence map, FrameLog log) {
        this.target = map.target();
        this.log = log;
        this.source = new Acceleration(map.pairSources(), map.sizeRatio());
        this.output = new Acceleration(map.pairTargets(), 1.0);
        this.transfer = new Acceleration(map.pairTargets(), 1.0);
    }

    /**
     * Figures fed frame by frame ({@link #add}) by the pass that already has each frame's positions
     * and sums: the last stage's {@link TransferFloor}, whose instance is the one-stage one.
     */
    static RunFigures accumulating(Correspondence map, FrameLog log) {
        return new RunFigures(map, log);
    }

    /**
     * Measures {@code output} and {@code transfer} (on {@code map.target()}) against {@code dgp},
     * the instance of {@code source} along {@code map}; writes the per-frame residuals into
     * {@code log}. {@code turn}: the rotation of the source's positions into the target's world
     * (null: none).
     */
    static RunFigures measure(Motion source, Motion output, Motion transfer, DynDgp dgp, Correspondence map,
            double[] turn, FrameLog log) {
        Skeleton target = output.skeleton();
        RunFigures figures = new RunFigures(map, log);
        ForwardKinematics sourceFk = new ForwardKinematics(source.skeleton());
        ForwardKinematics outFk = new ForwardKinematics(target);
        ForwardKinematics baseFk = new ForwardKinematics(target);
        int sourceSize = 3 * source.skeleton().vertexCount();
        int size = 3 * target.vertexCount();
        double[] s = new double[sourceSize];
        double[] previousS = new double[sourceSize];
        double[] o = new double[size];
        double[] b = new double[size];
        double[] sourceRow = new double[source.skeleton().channelCount()];
        double[] row = new double[target.channelCount()];
        double[] sums = new double[3];
        DynDgp.PairBuffers buffers = dgp.pairBuffers();
        for (int t = 0; t < source.frameCount(); t++) {
            System.arraycopy(sourceFk.compute(source.copyFrame(t, sourceRow)).positions(), 0, s, 0, sourceSize);
            PoseTransfer.turn(turn, s);
            System.arraycopy(outFk.compute(output.copyFrame(t, row)).positions(), 0, o, 0, size);
            System.arraycopy(baseFk.compute(transfer.copyFrame(t, row)).positions(), 0, b, 0, size);
            // the terms' sums without the terms (the figures need no inter-frame terms)
            dgp.pairSums(t == 0 ? s : previousS, s, o, b, sums, buffers);
            figures.add(t, sums[0], sums[1], sums[2], s, o, b);
            double[] swap = previousS;
            previousS = s;
            s = swap;
        }
        return figures;
    }

    /**
     * Frame t (t = 0, 1, … in order) with its terms' Σ π δ² ({@code den}) and Σ π (d − δ)² at the
     * output and the transfer, the source's positions {@code s} (in the target's world), the output's
     * {@code o} and the transfer's {@code b}.
     */
    void add(int t, double den, double num, double tnum, double[] s, double[] o, double[] b) {
        log.residuals(t, DynDgp.relativeResidual(num, den), DynDgp.relativeResidual(tnum, den));
        numerator += num;
        transferNumerator += tnum;
        denominator += den;
        boneError = Math.max(boneError, boneError(o, b));
        source.add(s);
        output.add(o);
        transfer.add(b);
    }

    /**
     * The largest difference between a bone of the target as the output realises it and as the
     * transfer does (its OFFSET, or the position channels that replace it, carried unchanged from
     * the transfer). A method of its own: {@link #add} has no loop, so a cold run compiles no copy
     * of it on the stack.
     */
    private double boneError(double[] o, double[] b) {
        double largest = 0;
        for (int v = 0; v < target.vertexCount(); v++) {
            int p = target.parent(v);
            if (p >= 0) {
                largest = Math.max(largest, Math.abs(ForwardKinematics.distance(o, v, p)
                        - ForwardKinematics.distance(b, v, p)));
            }
        }
        return largest;
    }

    /** The pooled residual sqrt(Σ_t Σ π (d − δ)² / Σ_t Σ π δ²) of the output. */
    double residual() {
        return DynDgp.relativeResidual(numerator, denominator);
    }

    /** The same for the transfer. */
    double transferResidual() {
        return DynDgp.relativeResidual(transferNumerator, denominator);
    }

    double maxBoneLengthError() {
        return boneError;
    }

    double sourceAcceleration() {
        return source.mean();
    }

    /** The output's mean acceleration over the source's. */
    double accelerationRatio() {
        return source.ratio(output);
    }

    /** The transfer's mean acceleration over the source's. */
    double transferAccelerationRatio() {
        return source.ratio(transfer);
    }

    /**
     * The run's summary: these figures, the instance's size ({@code dgp}: the one-stage instance), the
     * solver's work from {@code log} and the wall time {@code seconds} of the frame loops.
     */
    RunSummary summary(FrameLog log, int stages, DynDgp dgp, double delta, double seconds) {
        int frames = log.frameCount();
        long iterations = 0;
        long evaluations = 0;
        int maxIterations = 0;
        int maxEvaluations = 0;
        for (int t = 0; t < frames; t++) {
            iterations += log.iterations(t);
            evaluations += log.evaluations(t);
            maxIterations = Math.max(maxIterations, log.iterations(t));
            maxEvaluations = Math.max(maxEvaluations, log.evaluations(t));
        }
        return new RunSummary(frames, stages,
                new RunSummary.Instance(dgp.pairCount(), dgp.anchorCount(), dgp.anchorWeight(), delta),
                new RunSummary.Work(iterations, evaluations, maxIterations, maxEvaluations),
                new RunSummary.Figures(residual(), transferResidual(), maxBoneLengthError(), sourceAcceleration(),
                        accelerationRatio(), transferAccelerationRatio()),
                seconds);
    }

    /**
     * Running mean of ‖x^{t+1} − 2x^t + x^{t−1}‖ over the given vertices and frames, times
     * {@code scale}, fed one frame at a time.
     */
    private static final class Acceleration {
        private final int[] vertices;
        private final double scale;
        private double sum;
        private long count;
        private double[] before;
        private double[] now;
        private int seen;

        Acceleration(int[] vertices, double scale) {
            this.vertices = vertices;
            this.scale = scale;
        }

        void add(double[] next) {
            if (before == null) {
                before = new double[next.length];
                now = new double[next.length];
            }
            if (seen >= 2) {
                for (int v : vertices) {
                    int i = 3 * v;
                    double ax = next[i] - 2 * now[i] + before[i];
                    double ay = next[i + 1] - 2 * now[i + 1] + before[i + 1];
                    double az = next[i + 2] - 2 * now[i + 2] + before[i + 2];
                    sum += scale * Math.sqrt(ax * ax + ay * ay + az * az);
                    count++;
                }
            }
            double[] swap = before;
            before = now;
            now = swap;
            System.arraycopy(next, 0, now, 0, next.length);
            seen++;
        }

        double mean() {
            return count == 0 ? 0 : sum / count;
        }

        /** other's mean over this one's (1 when both are 0). */
        double ratio(Acceleration other) {
            double m = mean();
            return m == 0 ? (other.mean() == 0 ? 1 : Double.POSITIVE_INFINITY) : other.mean() / m;
        }
    }
}
