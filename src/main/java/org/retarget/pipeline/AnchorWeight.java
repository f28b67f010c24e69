package org.retarget.pipeline;

import org.retarget.dgp.DynDgp;

/**
 * The weight of the inter-frame terms (and, by default, of the planted-feet terms): a number, or a
 * multiple of the instance's balanced weight Σ_e π_path(e) / (number of inter-frame terms)
 * ({@link DynDgp#balancedAnchorWeight()}; 11.8 on a CMU skeleton, 8.4 on ACCAD's). A multiple scales
 * with the skeleton: the intra-frame pairs grow as the square of the vertex count, the inter-frame
 * terms only linearly, so a fixed number weighs less on a bigger skeleton.
 *
 * @param value the weight, or the multiple when {@code perBalanced}; finite, > 0
 * @param perBalanced whether {@code value} multiplies the balanced weight
 */
public record AnchorWeight(double value, boolean perBalanced) {

    public AnchorWeight {
        if (!(value > 0) || Double.isInfinite(value)) {
            throw new IllegalArgumentException("anchor weight must be > 0, was " + value);
        }
    }

    /** The weight {@code w} (the paper: 1). */
    public static AnchorWeight of(double w) {
        return new AnchorWeight(w, false);
    }

    /** {@code multiple} × the balanced weight. */
    public static AnchorWeight balanced(double multiple) {
        return new AnchorWeight(multiple, true);
    }

    /** The weight on {@code dgp}'s instance. */
    public double resolve(DynDgp dgp) {
        return perBalanced ? value * dgp.balancedAnchorWeight() : value;
    }

    /** {@code 40} or {@code 3.5x}, as {@code --anchor-weight} takes it. */
    @Override
    public String toString() {
        String number = value == Math.rint(value) ? Long.toString((long) value) : Double.toString(value);
        return perBalanced ? number + "x" : number;
    }
}
