package org.retarget.pipeline;

/**
 * How one contact of the source (a vertex pair and a span of frames, see
 * {@link org.retarget.analysis.Contacts}) fares in the angle-transfer and in the distance-based
 * result. Distances are means over the span's frames, in file units; {@code *Min} the smallest.
 */
public record ContactKept(String vertexA, String vertexB, int firstFrame, int lastFrame, double sourceDistance,
        double transferDistance, double dgpDistance, double sourceMin, double transferMin, double dgpMin) {

    /** |dgp − source| of the span means. */
    public double dgpError() {
        return Math.abs(dgpDistance - sourceDistance);
    }

    /** |transfer − source| of the span means. */
    public double transferError() {
        return Math.abs(transferDistance - sourceDistance);
    }
}
