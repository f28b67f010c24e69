package org.retarget.bvh;

import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Skeleton;

/**
 * How the position channels of a joint below a root are read. A root's position channels always
 * replace the OFFSET components they name (they place the figure). Below a root the readers of the
 * format disagree: Blender, bvhio and Holden's BVH.py replace the OFFSET component a channel names,
 * three.js and fairmotion add the channel to it, MakeHuman and bvhtoolbox ignore it. In the model a
 * joint's channel values are its local translation {@code t} whatever the reading (see
 * {@code skeleton.ForwardKinematics}); a joint read by {@link #ADD} is marked
 * ({@link Skeleton#positionsAddedToOffset}) so that the reader adds its OFFSET to the file's values and
 * {@link BvhWriter} subtracts it again.
 */
public enum PositionReading {
    /** {@code t = p}: each position channel replaces the OFFSET component it names. */
    REPLACE,
    /** {@code t = o + p} below a root: each position channel is added to the OFFSET component it names. */
    ADD,
    /**
     * {@link #REPLACE}, but {@link #ADD} on a joint below a root whose position channels are near 0 in
     * every frame while the OFFSET components they name are not: {@code |p_f| ≤ NEAR_ZERO · |o|} in
     * every frame {@code f} of at least one, {@code p_f} the joint's position channel values and
     * {@code o ≠ 0} the OFFSET components they name. Replacing would give such a bone a length it has
     * in none of its frames (about 0: MakeHuman writes them so and reads them as the OFFSET); adding
     * and ignoring both give about the OFFSET.
     */
    AUTO;

    /**
     * The largest {@code |p_f| / |o|} that {@link #AUTO} reads as added (how it was chosen over the
     * shared files: docs/conventions.md).
     */
    public static final double NEAR_ZERO = 0.01;

    /** How the reader's warning about the joints {@link #AUTO} adds ends. */
    public static final String ADDED = "read as added to the OFFSET, as MakeHuman writes them (replacing it would"
            + " collapse those bones)";

    /** The option's word: {@code replace}, {@code add} or {@code auto}. */
    @Override
    public String toString() {
        return name().toLowerCase(java.util.Locale.ROOT);
    }

    /**
     * Per vertex of {@code s}, whether this reading adds its position channels to its OFFSET, for
     * the file's values {@code values} ({@code frames} rows, as read, not yet added).
     */
    boolean[] addedJoints(Skeleton s, double[] values, int frames) {
        boolean[] added = new boolean[s.vertexCount()];
        if (this == REPLACE) {
            return added;
        }
        int width = s.channelCount();
        for (int v = 0; v < s.vertexCount(); v++) {
            if (s.parent(v) >= 0 && hasPosition(s, v)) {
                added[v] = this == ADD || readsAsAdded(s, v, frames, (t, c) -> values[t * width + c]);
            }
        }
        return added;
    }

    /** A motion's values by frame and column (the column in the whole row). */
    @FunctionalInterface
    interface FrameValues {
        double value(int frame, int column);
    }

    /**
     * Whether {@link #AUTO} reads vertex {@code v} of {@code s}, a joint below a root with position
     * channels, as added: {@link #largestRatio} of its values at most {@link #NEAR_ZERO}.
     */
    static boolean readsAsAdded(Skeleton s, int v, int frames, FrameValues values) {
        return largestRatio(s, v, frames, values) <= NEAR_ZERO;
    }

    /** |o|² of vertex {@code v}'s OFFSET components that its position channels name. */
    static double offsetSquared(Skeleton s, int v) {
        double squared = 0;
        for (Channel c : s.channels(v)) {
            if (!c.isRotation()) {
                squared += s.offset(v, c.axis()) * s.offset(v, c.axis());
            }
        }
        return squared;
    }

    static boolean hasPosition(Skeleton s, int v) {
        for (Channel c : s.channels(v)) {
            if (!c.isRotation()) {
                return true;
            }
        }
        return false;
    }

    /**
     * The largest {@code |p_f| / |o|} over the frames of vertex {@code v}'s position channels in
     * {@code values}; infinite where {@code o = 0} or there is no frame.
     */
    static double largestRatio(Skeleton s, int v, int frames, FrameValues values) {
        double offsetSquared = offsetSquared(s, v);
        if (!(offsetSquared > 0) || frames == 0) {
            return Double.POSITIVE_INFINITY;
        }
        int start = s.channelStart(v);
        double largest = 0;
        for (int t = 0; t < frames; t++) {
            double squared = 0;
            for (int k = 0; k < s.channelCount(v); k++) {
                if (!s.channel(v, k).isRotation()) {
                    double p = values.value(t, start + k);
                    squared += p * p;
                }
            }
            largest = Math.max(largest, squared);
        }
        return Math.sqrt(largest / offsetSquared);
    }
}
