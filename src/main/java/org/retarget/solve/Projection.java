package org.retarget.solve;

/** The Euclidean projection onto a closed convex set, in place. */
@FunctionalInterface
public interface Projection {
    /** Replaces {@code x} by its projection. */
    void project(double[] x);
}
