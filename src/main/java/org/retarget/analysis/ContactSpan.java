package org.retarget.analysis;

/**
 * A run of frames in which two contact-prone vertices were within the contact threshold of each
 * other (short gaps merged, see {@link ContactOptions#mergeGapFrames()}).
 *
 * @param vertexA     the vertex with the smaller index
 * @param vertexB     the other vertex
 * @param nameA       name of {@code vertexA} (End Sites are {@code <parent>_End})
 * @param nameB       name of {@code vertexB}
 * @param firstFrame  first frame of the span, counted from 0
 * @param lastFrame   last frame of the span, inclusive
 * @param minDistance smallest distance of the pair over the span, in the file's length unit
 * @param minFrame    the frame where {@code minDistance} occurs
 */
public record ContactSpan(int vertexA, int vertexB, String nameA, String nameB, int firstFrame, int lastFrame,
        double minDistance, int minFrame) {

    /** Number of frames in the span. */
    public int frameCount() {
        return lastFrame - firstFrame + 1;
    }

    /** {@code nameA–nameB}, for reports. */
    public String pairName() {
        return nameA + "\u2013" + nameB;
    }
}
