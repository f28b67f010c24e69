package org.retarget.dgp;

import java.util.Arrays;

/**
 * The distance terms of one frame t of the dynDGP (Section IV), in parallel primitive arrays:
 * <pre>
 *   σ_t(θ) = Σ_e π_e (‖x_a(θ) − x_b(θ)‖ − δ_e)²  +  Σ_k w_k (‖x_{u_k}(θ) − y_k‖ − d_k)²
 * </pre>
 * Intra-frame pairs {@code (pairA[e], pairB[e])} with target {@code pairTarget[e]} (δ) and priority
 * {@code pairPriority[e]} (π); inter-frame anchors: vertex {@code anchorVertex[k]} pulled toward
 * distance {@code anchorTarget[k]} from the fixed point {@code anchorPosition[3k..3k+3)} (the
 * already solved position at t−1 for the paper's inter-frame distance, or a predicted target
 * position with distance 0), weight {@code anchorPriority[k]}.
 *
 * <p>The arrays are not copied: whoever builds an instance hands them over and must not change
 * them afterwards; {@code pairA} and {@code pairB} may be shared by all frames of one build.
 */
public record FrameInstance(
        int[] pairA, int[] pairB, double[] pairTarget, double[] pairPriority,
        int[] anchorVertex, double[] anchorPosition, double[] anchorTarget, double[] anchorPriority) {

    public int pairCount() {
        return pairA.length;
    }

    public int anchorCount() {
        return anchorVertex.length;
    }

    /**
     * These terms plus {@code count} anchors at distance 0: anchor i pulls vertex {@code vertex[i]}
     * toward its own position in {@code positions} (three per vertex) with weight {@code weight[i]};
     * these terms themselves when {@code count} is 0.
     */
    public FrameInstance withAnchorsAt(int count, int[] vertex, double[] weight, double[] positions) {
        if (count == 0) {
            return this;
        }
        int k = anchorVertex.length;
        int[] v = Arrays.copyOf(anchorVertex, k + count);
        double[] position = Arrays.copyOf(anchorPosition, 3 * (k + count));
        double[] distance = Arrays.copyOf(anchorTarget, k + count);
        double[] w = Arrays.copyOf(anchorPriority, k + count);
        for (int i = 0; i < count; i++) {
            v[k + i] = vertex[i];
            System.arraycopy(positions, 3 * vertex[i], position, 3 * (k + i), 3);
            w[k + i] = weight[i];
        }
        return new FrameInstance(pairA, pairB, pairTarget, pairPriority, v, position, distance, w);
    }

    /** These terms with the intra-frame targets and priorities {@code target} and {@code priority} (same pairs; not copied). */
    public FrameInstance withPairs(double[] target, double[] priority) {
        if (target.length != pairA.length || priority.length != pairA.length) {
            throw new IllegalArgumentException("expected " + pairA.length + " targets and priorities");
        }
        return new FrameInstance(pairA, pairB, target, priority, anchorVertex, anchorPosition, anchorTarget,
                anchorPriority);
    }
}
