package org.retarget.pipeline;

import java.util.Arrays;
import org.retarget.dgp.FrameInstance;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.Skeleton;

/**
 * The posture terms of a stage ({@link DgpSettings#postureWeight()}; not in the paper): one anchor per
 * vertex of the instance that the angles move (not a root), at distance 0 from where the angle
 * transfer puts it:
 * <pre>  Σ_u w_u ‖x_u(θ) − x̃_u^t‖²,   x̃^t the transfer's positions of frame t,</pre>
 * w_u = w_P on the arms (each arm's clavicle joint, else its upper-arm joint, and below:
 * {@link BodyMap#arms()}) and k w_P on the trunk, head and legs, k = {@value #TRUNK_FACTOR} with the
 * edit's reach ({@link EditReach}: only the freed joints' vertices feel the terms), else 1. The transfer
 * keeps every joint's world direction, so these terms keep what no edited distance asks to change
 * where the source had it: without them the rescaled distances of pairs spanning the whole body (a
 * hand and a foot, whose path ratio τ̂/τ is exact only for a straight chain) bend the torso to absorb
 * an edit and slide the feet; the arms' lighter weight leaves the hands to the distances that keep
 * their contacts (docs/quality.md).
 */
final class PostureTerms {
    /** The weight of the trunk's, head's and legs' terms over the arms' with the edit's reach. */
    static final double TRUNK_FACTOR = 10;

    private final int[] vertices;
    private final double[] weights;

    private PostureTerms(int[] vertices, double[] weights) {
        this.vertices = vertices;
        this.weights = weights;
    }

    /**
     * The terms on {@code instanceVertices} of {@code target} (roots left out): {@code weight} on the
     * arms' vertices, {@code trunkFactor} × {@code weight} on the others.
     */
    static PostureTerms of(Skeleton target, int[] instanceVertices, double weight, double trunkFactor) {
        boolean[] arm = new boolean[target.vertexCount()];
        for (BodyMap.Arm a : BodyMap.of(target).arms()) {
            int top = a.clavicle() >= 0 ? a.clavicle() : a.upperArm();
            if (top >= 0) {
                arm[top] = true;
            }
        }
        // parents come before their children in a BVH tree
        for (int v = 0; v < arm.length; v++) {
            int p = target.parent(v);
            arm[v] = arm[v] || (p >= 0 && arm[p]);
        }
        int[] vertices = Arrays.stream(instanceVertices).filter(v -> target.parent(v) >= 0).toArray();
        double[] weights = new double[vertices.length];
        for (int i = 0; i < vertices.length; i++) {
            weights[i] = arm[vertices[i]] ? weight : trunkFactor * weight;
        }
        return new PostureTerms(vertices, weights);
    }

    /** {@code terms} plus the posture terms toward {@code transferPositions} (three per target vertex). */
    FrameInstance addTo(FrameInstance terms, double[] transferPositions) {
        return terms.withAnchorsAt(vertices.length, vertices, weights, transferPositions);
    }
}
