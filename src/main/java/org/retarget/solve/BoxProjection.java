package org.retarget.solve;

import java.util.Arrays;

/**
 * Projection onto the box {@code lower ≤ x ≤ upper} (componentwise clamping). Immutable: the
 * factories copy the bounds.
 */
public final class BoxProjection implements Projection {
    private final double[] lower;
    private final double[] upper;

    private BoxProjection(double[] lower, double[] upper) {
        this.lower = lower;
        this.upper = upper;
    }

    /**
     * The box {@code [lower, upper]}; both arrays are copied. Bounds may be infinite; each lower bound
     * must not exceed its upper bound.
     */
    public static BoxProjection of(double[] lower, double[] upper) {
        if (lower.length != upper.length) {
            throw new IllegalArgumentException("lower has " + lower.length + " bounds, upper has "
                    + upper.length);
        }
        for (int i = 0; i < lower.length; i++) {
            if (!(lower[i] <= upper[i])) {
                throw new IllegalArgumentException("bound " + i + ": lower " + lower[i]
                        + " is not <= upper " + upper[i]);
            }
        }
        return new BoxProjection(lower.clone(), upper.clone());
    }

    /** The box {@code [center − radius, center + radius]} around each component; {@code center} is read, not kept. */
    public static BoxProjection around(double[] center, double radius) {
        if (!(radius >= 0)) {
            throw new IllegalArgumentException("radius must be >= 0, was " + radius);
        }
        double[] lo = new double[center.length];
        double[] hi = new double[center.length];
        for (int i = 0; i < center.length; i++) {
            lo[i] = center[i] - radius;
            hi[i] = center[i] + radius;
        }
        return of(lo, hi);
    }

    /** The box of all of R^n (no constraint). */
    public static BoxProjection unbounded(int dimension) {
        double[] lo = new double[dimension];
        double[] hi = new double[dimension];
        Arrays.fill(lo, Double.NEGATIVE_INFINITY);
        Arrays.fill(hi, Double.POSITIVE_INFINITY);
        return new BoxProjection(lo, hi);
    }

    /** This box intersected with another of the same dimension; throws if they do not meet. */
    public BoxProjection intersect(BoxProjection other) {
        if (other.lower.length != lower.length) {
            throw new IllegalArgumentException("dimensions differ: " + lower.length + " and "
                    + other.lower.length);
        }
        double[] lo = new double[lower.length];
        double[] hi = new double[lower.length];
        for (int i = 0; i < lo.length; i++) {
            lo[i] = Math.max(lower[i], other.lower[i]);
            hi[i] = Math.min(upper[i], other.upper[i]);
        }
        return of(lo, hi);
    }

    public int dimension() {
        return lower.length;
    }

    /** A copy of the lower bounds. */
    public double[] lower() {
        return lower.clone();
    }

    /** A copy of the upper bounds. */
    public double[] upper() {
        return upper.clone();
    }

    @Override
    public void project(double[] x) {
        if (x.length != lower.length) {
            throw new IllegalArgumentException("point has " + x.length + " components, box has "
                    + lower.length);
        }
        for (int i = 0; i < x.length; i++) {
            double v = x[i];
            if (v < lower[i]) {
                x[i] = lower[i];
            } else if (v > upper[i]) {
                x[i] = upper[i];
            }
        }
    }
}
