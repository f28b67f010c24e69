package org.retarget.pipeline;

import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;

/**
 * Per-frame accelerations of a clip (test helper): a_t = the mean over the vertices of
 * ‖x^{t+1} − 2x^t + x^{t−1}‖ (0 at the first and last frame), and the worst frame of an output against
 * the larger of the source's and the transfer's there (the clips on one tree: the same vertices), at
 * least {@value #STILL} of their clip mean, so a frame where both stand still ranks by the output's own.
 */
public final class FrameAccelerations {
    /** The least reference acceleration, as a fraction of the clip's mean of max(source's, transfer's). */
    static final double STILL = 1e-3;

    private FrameAccelerations() {
    }

    /**
     * The worst frame of an output: its index, a_t of the output, of the source, of the transfer, and
     * the least reference ({@value #STILL} of the clip's mean).
     */
    public record Worst(int frame, double output, double source, double transfer, double least) {
        /** a_t of the output over the larger of the source's, the transfer's and the least reference. */
        public double ratio() {
            double reference = Math.max(least, Math.max(source, transfer));
            return reference > 0 ? output / reference : output > 0 ? Double.POSITIVE_INFINITY : 0;
        }
    }

    /** a_t of every frame of {@code motion}. */
    public static double[] of(Motion motion) {
        double[] x = ForwardKinematics.positionsOfAllFrames(motion);
        int frames = motion.frameCount();
        int stride = x.length / Math.max(1, frames);
        int vertices = stride / 3;
        double[] a = new double[frames];
        for (int t = 1; t + 1 < frames; t++) {
            double sum = 0;
            for (int i = t * stride; i < (t + 1) * stride; i += 3) {
                double ax = x[i + stride] - 2 * x[i] + x[i - stride];
                double ay = x[i + 1 + stride] - 2 * x[i + 1] + x[i + 1 - stride];
                double az = x[i + 2 + stride] - 2 * x[i + 2] + x[i + 2 - stride];
                sum += Math.sqrt(ax * ax + ay * ay + az * az);
            }
            a[t] = sum / vertices;
        }
        return a;
    }

    /** The frames of {@code output}, sorted by {@link Worst#ratio()}, worst first. */
    public static Worst[] ranked(Motion output, Motion source, Motion transfer) {
        double[] o = of(output);
        double[] s = of(source);
        double[] r = of(transfer);
        double mean = 0;
        for (int t = 0; t < o.length; t++) {
            mean += Math.max(s[t], r[t]) / o.length;
        }
        Worst[] all = new Worst[o.length];
        for (int t = 0; t < o.length; t++) {
            all[t] = new Worst(t, o[t], s[t], r[t], STILL * mean);
        }
        java.util.Arrays.sort(all, (a, b) -> Double.compare(b.ratio(), a.ratio()));
        return all;
    }

    /** The worst frame of {@code output} ({@link #ranked}'s first); frame −1 and NaN without three frames. */
    public static Worst worst(Motion output, Motion source, Motion transfer) {
        if (output.frameCount() < 3) {
            return new Worst(-1, Double.NaN, Double.NaN, Double.NaN, Double.NaN);
        }
        return ranked(output, source, transfer)[0];
    }
}
