package org.retarget.solve;

/** A differentiable function of {@code x}. */
@FunctionalInterface
public interface Objective {
    /**
     * Returns f(x) and writes ∇f(x) into {@code gradient} (same length as {@code x}). Must not keep
     * or change {@code x}.
     */
    double valueAndGradient(double[] x, double[] gradient);
}
