package org.retarget.analysis;

/**
 * Settings of contact detection.
 *
 * @param thresholdFraction two vertices are in contact when closer than this fraction of the
 *                          skeleton's {@link org.retarget.skeleton.Skeleton#height() height}
 * @param mergeGapFrames    spans of one pair separated by at most this many frames out of contact
 *                          are merged into one span
 * @param minBonesApart     only pairs at least this many bones (tree edges) apart are candidates,
 *                          so a hand never "touches" its own forearm
 */
public record ContactOptions(double thresholdFraction, int mergeGapFrames, int minBonesApart) {
    /** The default threshold, 0.05 × height. */
    public static final double DEFAULT_THRESHOLD_FRACTION = 0.05;
    /** Gaps of up to 4 frames (33 ms at 120 fps) do not split a contact. */
    public static final int DEFAULT_MERGE_GAP_FRAMES = 4;
    /** Pairs at least 4 bones apart, as in the brief. */
    public static final int DEFAULT_MIN_BONES_APART = 4;

    public ContactOptions {
        if (!(thresholdFraction > 0) || Double.isInfinite(thresholdFraction)) {
            throw new IllegalArgumentException("contact threshold must be > 0, was " + thresholdFraction);
        }
        if (mergeGapFrames < 0) {
            throw new IllegalArgumentException("merge gap must be >= 0 frames, was " + mergeGapFrames);
        }
        if (minBonesApart < 1) {
            throw new IllegalArgumentException("minimum bones apart must be >= 1, was " + minBonesApart);
        }
    }

    /** Threshold 0.05 × height, gaps of 4 frames merged, pairs at least 4 bones apart. */
    public static ContactOptions defaults() {
        return new ContactOptions(DEFAULT_THRESHOLD_FRACTION, DEFAULT_MERGE_GAP_FRAMES, DEFAULT_MIN_BONES_APART);
    }

    public ContactOptions withThresholdFraction(double fraction) {
        return new ContactOptions(fraction, mergeGapFrames, minBonesApart);
    }

    public ContactOptions withMergeGapFrames(int frames) {
        return new ContactOptions(thresholdFraction, frames, minBonesApart);
    }
}
