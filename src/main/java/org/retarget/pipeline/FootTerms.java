package org.retarget.pipeline;

import org.retarget.dgp.FrameInstance;
import org.retarget.skeleton.Correspondence;

/**
 * The planted-feet terms of a stage ({@link DgpSettings#footWeight()}; not in the paper): one
 * anchor per foot vertex planted at frame t ({@link PlantedFeet#weight} &gt; 0) that the
 * correspondence maps onto the target, at distance 0 from where the angle transfer puts it (the
 * source's feet on the target's legs and root), weighted footWeight × how planted it is.
 */
final class FootTerms {
    private final PlantedFeet feet;
    private final int[] footTarget;
    private final double weight;
    /** The frame's planted vertices and their weights (reused; the instance copies them). */
    private final int[] vertices;
    private final double[] weights;

    /** @param footTarget the target vertex of each of {@code feet}'s vertices, or −1 */
    FootTerms(PlantedFeet feet, int[] footTarget, double weight) {
        if (footTarget.length != feet.count()) {
            throw new IllegalArgumentException("one target vertex per foot vertex");
        }
        this.feet = feet;
        this.footTarget = footTarget;
        this.weight = weight;
        this.vertices = new int[feet.count()];
        this.weights = new double[feet.count()];
    }

    /** The feet of {@code feet} along {@code map}. */
    static FootTerms along(PlantedFeet feet, Correspondence map, double weight) {
        int[] footTarget = new int[feet.count()];
        for (int i = 0; i < footTarget.length; i++) {
            footTarget[i] = map.targetOf(feet.vertex(i));
        }
        return new FootTerms(feet, footTarget, weight);
    }

    /**
     * {@code terms} plus the anchors of the feet planted at frame {@code t};
     * {@code transferPositions} are the transfer's positions of the frame, three per target vertex.
     * {@code terms} itself when no foot is planted.
     */
    FrameInstance addTo(FrameInstance terms, int t, double[] transferPositions) {
        int count = 0;
        for (int i = 0; i < feet.count(); i++) {
            double planted = feet.weight(t, i);
            if (planted > 0 && footTarget[i] >= 0) {
                vertices[count] = footTarget[i];
                weights[count] = weight * planted;
                count++;
            }
        }
        return terms.withAnchorsAt(count, vertices, weights, transferPositions);
    }
}
