package org.retarget.solve;

/**
 * Settings of {@link SpgSolver}, the names of SPG2 (Birgin, Martínez and Raydan, SIAM J. Optim.
 * 10(4) 2000; ACM TOMS Algorithm 813).
 *
 * @param maxIterations stop after this many accepted steps (≥ 0)
 * @param maxEvaluations stop once this many objective evaluations were spent (≥ 1; the one at x0
 *     counts)
 * @param projectedGradientTolerance ε: stop when {@code ‖P(x − ∇f(x)) − x‖∞ ≤ ε} (≥ 0)
 * @param relativeDecreaseTolerance stop when the best value fell by at most this fraction of its
 *     magnitude over the last {@code memory} iterations; {@code 0} switches this test off
 * @param memory M, the number of past values of the GLL rule and the window of the relative
 *     decrease test (≥ 1; M = 1 makes GLL a monotone Armijo search)
 * @param rule the non-monotone acceptance rule
 * @param gamma γ ∈ (0, 1), the sufficient-decrease constant
 * @param sigma1 σ1, the safeguard of the quadratic backtracking step: α ≤ σ1 is halved, and a
 *     quadratic step below σ1 is replaced by α/2 (0 < σ1 < σ2 < 1)
 * @param sigma2 σ2: a quadratic step above σ2·α is replaced by α/2
 * @param lambdaMin the smallest spectral step (> 0)
 * @param lambdaMax the largest spectral step (≥ lambdaMin), also used when ⟨s, y⟩ ≤ 0
 * @param zhangHagerEta η ∈ [0, 1] of the Zhang–Hager rule (0 = monotone, 1 = average of all values)
 * @param stepDecreaseTolerance stop before the line search when the first-order decrease of the
 *     next step, −⟨g_k, d_k⟩, is at most this fraction of |f_k| (tested from the first iteration
 *     when a spectral step was carried in, else from the second); {@code 0} switches this test off
 * @param stepDecreaseFloor the same test's absolute floor: it also stops when −⟨g_k, d_k⟩ ≤ this
 *     (≥ 0; used only when {@code stepDecreaseTolerance} > 0)
 */
public record SpgOptions(int maxIterations, int maxEvaluations, double projectedGradientTolerance,
        double relativeDecreaseTolerance, int memory, NonMonotoneRule rule, double gamma,
        double sigma1, double sigma2, double lambdaMin, double lambdaMax, double zhangHagerEta,
        double stepDecreaseTolerance, double stepDecreaseFloor) {

    /** Checks every setting; messages carry the offending value. */
    public SpgOptions {
        if (maxIterations < 0) {
            throw new IllegalArgumentException("maxIterations must be >= 0, was " + maxIterations);
        }
        if (maxEvaluations < 1) {
            throw new IllegalArgumentException("maxEvaluations must be >= 1, was " + maxEvaluations);
        }
        if (!(projectedGradientTolerance >= 0)) {
            throw new IllegalArgumentException("projectedGradientTolerance must be >= 0, was "
                    + projectedGradientTolerance);
        }
        if (!(relativeDecreaseTolerance >= 0)) {
            throw new IllegalArgumentException("relativeDecreaseTolerance must be >= 0, was "
                    + relativeDecreaseTolerance);
        }
        if (memory < 1) {
            throw new IllegalArgumentException("memory must be >= 1, was " + memory);
        }
        if (rule == null) {
            throw new IllegalArgumentException("rule must be GLL or ZHANG_HAGER, was null");
        }
        if (!(gamma > 0 && gamma < 1)) {
            throw new IllegalArgumentException("gamma must be in (0, 1), was " + gamma);
        }
        if (!(sigma1 > 0 && sigma1 < sigma2 && sigma2 < 1)) {
            throw new IllegalArgumentException("need 0 < sigma1 < sigma2 < 1, was sigma1 = " + sigma1
                    + ", sigma2 = " + sigma2);
        }
        if (!(lambdaMin > 0 && lambdaMin <= lambdaMax && lambdaMax < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("need 0 < lambdaMin <= lambdaMax < infinity, was lambdaMin = "
                    + lambdaMin + ", lambdaMax = " + lambdaMax);
        }
        if (!(zhangHagerEta >= 0 && zhangHagerEta <= 1)) {
            throw new IllegalArgumentException("zhangHagerEta must be in [0, 1], was " + zhangHagerEta);
        }
        if (!(stepDecreaseTolerance >= 0)) {
            throw new IllegalArgumentException("stepDecreaseTolerance must be >= 0, was " + stepDecreaseTolerance);
        }
        if (!(stepDecreaseFloor >= 0)) {
            throw new IllegalArgumentException("stepDecreaseFloor must be >= 0, was " + stepDecreaseFloor);
        }
    }

    /**
     * The paper's defaults: M = 10, γ = 1e-4, σ1 = 0.1, σ2 = 0.9, λ ∈ [1e-30, 1e30], η = 0.99, GLL;
     * ε = 1e-6, the relative-decrease test off, at most 1000 iterations and 5000 evaluations.
     */
    public static SpgOptions defaults() {
        return new SpgOptions(1000, 5000, 1e-6, 0, 10, NonMonotoneRule.GLL, 1e-4, 0.1, 0.9, 1e-30, 1e30, 0.99, 0, 0);
    }

    public SpgOptions withMaxIterations(int n) {
        return new SpgOptions(n, maxEvaluations, projectedGradientTolerance, relativeDecreaseTolerance,
                memory, rule, gamma, sigma1, sigma2, lambdaMin, lambdaMax, zhangHagerEta, stepDecreaseTolerance, stepDecreaseFloor);
    }

    public SpgOptions withMaxEvaluations(int n) {
        return new SpgOptions(maxIterations, n, projectedGradientTolerance, relativeDecreaseTolerance,
                memory, rule, gamma, sigma1, sigma2, lambdaMin, lambdaMax, zhangHagerEta, stepDecreaseTolerance, stepDecreaseFloor);
    }

    public SpgOptions withProjectedGradientTolerance(double eps) {
        return new SpgOptions(maxIterations, maxEvaluations, eps, relativeDecreaseTolerance,
                memory, rule, gamma, sigma1, sigma2, lambdaMin, lambdaMax, zhangHagerEta, stepDecreaseTolerance, stepDecreaseFloor);
    }

    /** {@code 0} switches the relative-decrease test off. */
    public SpgOptions withRelativeDecreaseTolerance(double tolerance) {
        return new SpgOptions(maxIterations, maxEvaluations, projectedGradientTolerance, tolerance,
                memory, rule, gamma, sigma1, sigma2, lambdaMin, lambdaMax, zhangHagerEta, stepDecreaseTolerance, stepDecreaseFloor);
    }

    public SpgOptions withMemory(int m) {
        return new SpgOptions(maxIterations, maxEvaluations, projectedGradientTolerance, relativeDecreaseTolerance,
                m, rule, gamma, sigma1, sigma2, lambdaMin, lambdaMax, zhangHagerEta, stepDecreaseTolerance, stepDecreaseFloor);
    }

    public SpgOptions withRule(NonMonotoneRule r) {
        return new SpgOptions(maxIterations, maxEvaluations, projectedGradientTolerance, relativeDecreaseTolerance,
                memory, r, gamma, sigma1, sigma2, lambdaMin, lambdaMax, zhangHagerEta, stepDecreaseTolerance, stepDecreaseFloor);
    }

    public SpgOptions withGamma(double g) {
        return new SpgOptions(maxIterations, maxEvaluations, projectedGradientTolerance, relativeDecreaseTolerance,
                memory, rule, g, sigma1, sigma2, lambdaMin, lambdaMax, zhangHagerEta, stepDecreaseTolerance, stepDecreaseFloor);
    }

    public SpgOptions withSigmas(double s1, double s2) {
        return new SpgOptions(maxIterations, maxEvaluations, projectedGradientTolerance, relativeDecreaseTolerance,
                memory, rule, gamma, s1, s2, lambdaMin, lambdaMax, zhangHagerEta, stepDecreaseTolerance, stepDecreaseFloor);
    }

    public SpgOptions withLambdaRange(double min, double max) {
        return new SpgOptions(maxIterations, maxEvaluations, projectedGradientTolerance, relativeDecreaseTolerance,
                memory, rule, gamma, sigma1, sigma2, min, max, zhangHagerEta, stepDecreaseTolerance, stepDecreaseFloor);
    }

    public SpgOptions withZhangHagerEta(double eta) {
        return new SpgOptions(maxIterations, maxEvaluations, projectedGradientTolerance, relativeDecreaseTolerance,
                memory, rule, gamma, sigma1, sigma2, lambdaMin, lambdaMax, eta, stepDecreaseTolerance, stepDecreaseFloor);
    }

    /** {@code 0} switches the step-decrease test off. */
    public SpgOptions withStepDecreaseTolerance(double tolerance) {
        return new SpgOptions(maxIterations, maxEvaluations, projectedGradientTolerance, relativeDecreaseTolerance,
                memory, rule, gamma, sigma1, sigma2, lambdaMin, lambdaMax, zhangHagerEta, tolerance, stepDecreaseFloor);
    }

    /** The absolute floor of the step-decrease test (≥ 0). */
    public SpgOptions withStepDecreaseFloor(double floor) {
        return new SpgOptions(maxIterations, maxEvaluations, projectedGradientTolerance, relativeDecreaseTolerance,
                memory, rule, gamma, sigma1, sigma2, lambdaMin, lambdaMax, zhangHagerEta, stepDecreaseTolerance, floor);
    }
}
