package org.retarget.solve;

/** Why {@link SpgSolver#minimize} returned. */
public enum StopReason {
    /** {@code ‖P(x − ∇f(x)) − x‖∞ ≤ projectedGradientTolerance}: a first-order stationary point. */
    PROJECTED_GRADIENT,
    /**
     * The best value seen fell by less than {@code relativeDecreaseTolerance · |f_best(k − M)|} over
     * the last M iterations.
     */
    RELATIVE_DECREASE,
    /**
     * The next step's first-order decrease −⟨g_k, d_k⟩ was at most {@code stepDecreaseTolerance · |f_k|}.
     */
    STEP_DECREASE,
    /** {@code maxIterations} iterations were done. */
    MAX_ITERATIONS,
    /** {@code maxEvaluations} evaluations of the objective were spent. */
    MAX_EVALUATIONS
}
