package org.retarget.pipeline;

import java.util.Arrays;
import org.retarget.dgp.FrameInstance;
import org.retarget.skeleton.Skeleton;

/**
 * The posture terms of a stage ({@link DgpSettings#postureWeight()}; not in the paper): one anchor per
 * vertex of the instance that the angles move (not a root), at distance 0 from where the angle
 * transfer puts it, all of one small weight:
 * <pre>  w_P Σ_u ‖x_u(θ) − x̃_u^t‖²,   x̃^t the transfer's positions of frame t.</pre>
 * The transfer keeps every joint's world direction, so these terms keep what no edited distance asks
 * to change where the source had it: without them the rescaled distances of pairs spanning the whole
 * body (a hand and a foot, whose path ratio τ̂/τ is exact only for a straight chain) bend the torso to
 * absorb an edit of the legs or the clavicles (docs/quality.md).
 */
final class PostureTerms {
    private final int[] vertices;
    private final double[] weights;

    private PostureTerms(int[] vertices, double weight) {
        this.vertices = vertices;
        this.weights = new double[vertices.length];
        Arrays.fill(weights, weight);
    }

    /** The terms on {@code instanceVertices} of {@code target} (roots left out), each weighted {@code weight}. */
    static PostureTerms of(Skeleton target, int[] instanceVertices, double weight) {
        return new PostureTerms(Arrays.stream(instanceVertices).filter(v -> target.parent(v) >= 0).toArray(), weight);
    }

    /** {@code terms} plus the posture terms toward {@code transferPositions} (three per target vertex). */
    FrameInstance addTo(FrameInstance terms, double[] transferPositions) {
        return terms.withAnchorsAt(vertices.length, vertices, weights, transferPositions);
    }
}
