package org.retarget.skeleton;

import java.util.Arrays;

/**
 * An immutable motion: a skeleton and {@code frameCount} rows of channel values, rotations in
 * radians and positions in the file's length unit. Rows are stored flat, row after row.
 */
public final class Motion {
    private final Skeleton skeleton;
    private final double frameTimeSeconds;
    private final int frameCount;
    private final double[] values;

    private Motion(Skeleton skeleton, double frameTimeSeconds, int frameCount, double[] values) {
        this.skeleton = skeleton;
        this.frameTimeSeconds = frameTimeSeconds;
        this.frameCount = frameCount;
        this.values = values;
    }

    /**
     * A motion over {@code values}, {@code frameCount × skeleton.channelCount()} numbers, row after
     * row. The array is owned by the motion from now on: the caller must not change it.
     */
    public static Motion ofOwned(Skeleton skeleton, double frameTimeSeconds, int frameCount, double[] values) {
        if (values.length != (long) frameCount * skeleton.channelCount()) {
            throw new IllegalArgumentException("expected " + (long) frameCount * skeleton.channelCount()
                    + " values for " + frameCount + " frames, was " + values.length);
        }
        return new Motion(skeleton, frameTimeSeconds, frameCount, values);
    }

    public Skeleton skeleton() {
        return skeleton;
    }

    public double frameTimeSeconds() {
        return frameTimeSeconds;
    }

    public int frameCount() {
        return frameCount;
    }

    /** Channel {@code column} of frame {@code frame}. */
    public double value(int frame, int column) {
        return values[frame * skeleton.channelCount() + column];
    }

    /** Copies frame {@code frame} into {@code row} (length ≥ channel count) and returns it. */
    public double[] copyFrame(int frame, double[] row) {
        int c = skeleton.channelCount();
        System.arraycopy(values, frame * c, row, 0, c);
        return row;
    }

    /** A new array with frame {@code frame}. */
    public double[] frame(int frame) {
        return copyFrame(frame, new double[skeleton.channelCount()]);
    }

    /** A copy of all values, row after row. */
    public double[] values() {
        return values.clone();
    }

    /** The same channel values on another skeleton of the same topology (angle transfer). */
    public Motion onSkeleton(Skeleton other) {
        if (!skeleton.sameTopology(other)) {
            throw new IllegalArgumentException("the skeletons differ in joints or channels");
        }
        return new Motion(other, frameTimeSeconds, frameCount, values);
    }

    /** Frames {@code from} (inclusive) to {@code to} (exclusive). */
    public Motion frames(int from, int to) {
        int c = skeleton.channelCount();
        return new Motion(skeleton, frameTimeSeconds, to - from, Arrays.copyOfRange(values, from * c, to * c));
    }

    @Override
    public String toString() {
        return "Motion[" + frameCount + " frames of " + skeleton + ", " + frameTimeSeconds + " s]";
    }
}
