package org.retarget.pipeline;

import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Skeleton;

/**
 * What happens to the root's position channels when the morphology changes (METHOD.md §3).
 *
 * <ul>
 * <li>{@link #COPY}: the source values, unchanged (the default; right when the legs keep their
 *     length).</li>
 * <li>{@link #SCALE}: multiplied by the hip-height ratio {@code h(target) / h(source)}, so that
 *     shorter legs do not leave the feet floating and longer ones do not sink them. The up-axis
 *     component is scaled about 0 (the floor of the file), the two horizontal components about
 *     their value on frame 0 (the clip starts where it started; the travelled distance scales).</li>
 * </ul>
 *
 * <p>Hip height {@code h}: in posture 0 (all channels zero, offsets only, eq. (1)), the root's
 * height above the lowest vertex (joint or End Site) along the up axis. It is taken from offsets
 * alone, so that it compares the two skeletons and not the two clips.
 */
public enum RootTranslation {
    COPY,
    SCALE;

    /**
     * The hip height of {@code skeleton} along {@code upAxis} (0, 1, 2 for x, y, z): the first
     * root's coordinate minus the smallest coordinate of any vertex, in posture 0. A lowest vertex
     * above the root (an upside-down rest pose) gives a negative value.
     */
    public static double hipHeight(Skeleton skeleton, int upAxis) {
        double[] x = skeleton.restPositions();
        double lowest = Double.POSITIVE_INFINITY;
        for (int v = 0; v < skeleton.vertexCount(); v++) {
            lowest = Math.min(lowest, x[3 * v + upAxis]);
        }
        return x[upAxis] - lowest;
    }

    /**
     * The factor applied to the root translation: 1 for {@link #COPY}; for {@link #SCALE} the
     * hip-height ratio. Fails when the source hip height is not positive (no meaningful ratio: the
     * up axis is probably another one).
     */
    public double factor(Skeleton source, Skeleton target, int upAxis) {
        if (this == COPY) {
            return 1.0;
        }
        double before = hipHeight(source, upAxis);
        double after = hipHeight(target, upAxis);
        if (!(before > 0)) {
            throw new NoHipHeight("the root is not above the lowest point of the rest pose along "
                    + "xyz".charAt(upAxis) + " (hip height " + before + ")");
        }
        return after / before;
    }

    /** {@link #SCALE} on a source whose hip height is not positive: no meaningful ratio. */
    public static final class NoHipHeight extends IllegalArgumentException {
        private static final long serialVersionUID = 1L;

        NoHipHeight(String message) {
            super(message);
        }
    }

    /**
     * Scales the root position channels of the rows {@code values} (row after row, changed in place)
     * by {@code factor}, vertical about 0 and horizontal about frame 0's value. Every root of the
     * forest is treated.
     */
    public static void scaleRootChannels(Skeleton skeleton, double[] values, int frameCount, int upAxis,
            double factor) {
        if (factor == 1.0 || frameCount == 0) {
            return;
        }
        int width = skeleton.channelCount();
        for (int v = 0; v < skeleton.vertexCount(); v++) {
            if (skeleton.parent(v) >= 0) {
                continue;
            }
            int start = skeleton.channelStart(v);
            for (int k = 0; k < skeleton.channelCount(v); k++) {
                Channel c = skeleton.channel(v, k);
                if (c.isRotation()) {
                    continue;
                }
                int column = start + k;
                double anchor = c.axis() == upAxis ? 0.0 : values[column];
                for (int t = 0; t < frameCount; t++) {
                    int i = t * width + column;
                    values[i] = anchor + factor * (values[i] - anchor);
                }
            }
        }
    }
}
