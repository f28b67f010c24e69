package org.retarget.solve;

import java.util.OptionalDouble;

import java.util.Arrays;

/**
 * The non-monotone spectral projected gradient method SPG2 of Birgin, Martínez and Raydan (SIAM J.
 * Optim. 10(4) 2000, Algorithm 2.2; ACM TOMS 27(3) 2001, Algorithm 813), minimising a smooth
 * {@link Objective} over a closed convex set given by its {@link Projection}:
 * <pre>
 *   d_k = P(x_k − λ_k g_k) − x_k                         (spectral projected gradient direction)
 *   accept x_k + α d_k when  f(x_k + α d_k) ≤ f_ref + γ α ⟨g_k, d_k⟩
 *     GLL:          f_ref = max(f_k, …, f_{k−M+1})
 *     Zhang–Hager:  f_ref = C_k,  C_{k+1} = (η Q_k C_k + f_{k+1}) / Q_{k+1},  Q_{k+1} = η Q_k + 1
 *   backtrack (GLL): α ← α/2 if α ≤ σ1, else α_q = −⟨g,d⟩ α² / (2 (f(x+αd) − f − α⟨g,d⟩)),
 *                    replaced by α/2 when outside [σ1, σ2 α];   (Zhang–Hager: α ← α/2)
 *   λ_{k+1} = ⟨s,s⟩/⟨s,y⟩ clamped to [λmin, λmax] (λmax when ⟨s,y⟩ ≤ 0), s = x_{k+1} − x_k, y = g_{k+1} − g_k
 *   λ_0 = 1/‖P(x_0 − g_0) − x_0‖∞ (clamped), or a step carried over from a previous solve.
 * </pre>
 * Stops on {@code ‖P(x − g) − x‖∞ ≤ ε}, on a small relative decrease of the best value over the
 * last M iterations (if enabled), on a small first-order decrease of the next step relative to the
 * value, {@code −⟨g_k, d_k⟩ ≤ max(τ_s |f_k|, φ)} (if enabled; with the spectral step this is twice
 * the decrease a quadratic model of curvature 1/λ_k predicts), on the iteration limit or on the
 * evaluation limit, whichever comes first, and returns the best point among all evaluated ones (a
 * non-monotone method may end above it). A trial point whose value is NaN or infinite is rejected by the line search.
 *
 * <p>The objective is evaluated with its gradient at every trial point ({@link Objective} has one
 * method); every call counts as one evaluation. The solver keeps its work arrays between calls (no
 * allocation inside the iteration loop) and is therefore not thread-safe: use one per thread.
 */
public final class SpgSolver {
    private final SpgOptions options;
    private int dimension = -1;
    private double[] x;
    private double[] g;
    private double[] xTrial;
    private double[] gTrial;
    private double[] d;
    private double[] best;
    private final double[] lastValues;
    private final double[] bestHistory;

    public SpgSolver(SpgOptions options) {
        this.options = options;
        this.lastValues = new double[options.memory()];
        this.bestHistory = new double[options.memory() + 1];
    }

    public SpgOptions options() {
        return options;
    }

    /**
     * Minimises {@code f} over the set of {@code p}, starting from the projection of {@code x0}
     * (which is not changed).
     *
     * @param initialSpectralStep empty for the paper's start λ0 = 1/‖P(x0 − g0) − x0‖∞ (TOMS 813), or
     *     a positive number (e.g. {@link SpgResult#lastSpectralStep()} of the previous frame) to carry
     *     λ over; clamped to [λmin, λmax]
     * @throws IllegalStateException if f(x0) is not finite
     */
    public SpgResult minimize(Objective f, Projection p, double[] x0, OptionalDouble initialSpectralStep) {
        return minimize(f, p, x0, initialSpectralStep, null);
    }

    /**
     * {@link #minimize(Objective, Projection, double[], OptionalDouble)} with a diagonal scaling of the
     * spectral step (preconditioned SPG): d_k = P(x_k − λ_k D g_k) − x_k, λ_{k+1} = ⟨s, D⁻¹s⟩/⟨s, y⟩,
     * λ_0 = 1/‖P(x_0 − D g_0) − x_0‖∞. For a box, P stays the componentwise clamp. The stop tests are
     * those of the unscaled method.
     *
     * @param scale D, one positive number per variable (not changed), or null for D = I
     */
    public SpgResult minimize(Objective f, Projection p, double[] x0, OptionalDouble initialSpectralStep,
            double[] scale) {
        if (scale != null && scale.length != x0.length) {
            throw new IllegalArgumentException("scale has " + scale.length + " entries, x0 " + x0.length);
        }
        if (initialSpectralStep.isPresent() && !(initialSpectralStep.getAsDouble() > 0)) {
            throw new IllegalArgumentException("initialSpectralStep must be > 0, was "
                    + initialSpectralStep.getAsDouble());
        }
        allocate(x0.length);
        final int n = x0.length;
        final int memory = options.memory();
        final double eps = options.projectedGradientTolerance();
        final double relTol = options.relativeDecreaseTolerance();
        final double stepTol = options.stepDecreaseTolerance();
        final double stepFloor = options.stepDecreaseFloor();
        final int maxIterations = options.maxIterations();
        final int maxEvaluations = options.maxEvaluations();
        final double gamma = options.gamma();
        final double sigma1 = options.sigma1();
        final double sigma2 = options.sigma2();
        final double lambdaMin = options.lambdaMin();
        final double lambdaMax = options.lambdaMax();
        final double eta = options.zhangHagerEta();
        final boolean gll = options.rule() == NonMonotoneRule.GLL;

        double[] xk = this.x;
        double[] gk = this.g;
        double[] xt = this.xTrial;
        double[] gt = this.gTrial;
        final double[] dk = this.d;
        final double[] xBest = this.best;

        System.arraycopy(x0, 0, xk, 0, n);
        p.project(xk);
        double fk = f.valueAndGradient(xk, gk);
        int evaluations = 1;
        if (!Double.isFinite(fk)) {
            throw new IllegalStateException("the objective is not finite at the start point: " + fk);
        }
        double fBest = fk;
        System.arraycopy(xk, 0, xBest, 0, n);
        double pg = projectedGradientNorm(p, xk, gk, null, dk, n);
        double pgScaled = scale == null ? pg : projectedGradientNorm(p, xk, gk, scale, dk, n);

        double lambda;
        // the first iteration's step is a spectral one only when it was carried in
        final int firstStepTest = initialSpectralStep.isEmpty() ? 1 : 0;
        if (initialSpectralStep.isEmpty()) {
            lambda = pgScaled > 0 ? clamp(1 / pgScaled, lambdaMin, lambdaMax) : lambdaMax;
        } else {
            lambda = clamp(initialSpectralStep.getAsDouble(), lambdaMin, lambdaMax);
        }

        Arrays.fill(lastValues, Double.NEGATIVE_INFINITY);
        lastValues[0] = fk;
        double zhC = fk;
        double zhQ = 1;
        bestHistory[0] = fBest;

        int iterations = 0;
        StopReason reason;
        outer:
        while (true) {
            if (pg <= eps) {
                reason = StopReason.PROJECTED_GRADIENT;
                break;
            }
            if (iterations >= maxIterations) {
                reason = StopReason.MAX_ITERATIONS;
                break;
            }
            if (evaluations >= maxEvaluations) {
                reason = StopReason.MAX_EVALUATIONS;
                break;
            }
            // d = P(x − λDg) − x and ⟨g, d⟩
            gradientStep(xk, gk, lambda, scale, dk, n);
            p.project(dk);
            double gtd = differenceAndSlope(dk, xk, gk, n);
            if (stepTol > 0 && iterations >= firstStepTest
                    && -gtd <= Math.max(stepTol * Math.abs(fk), stepFloor)) {
                reason = StopReason.STEP_DECREASE;
                break;
            }
            double fRef;
            if (gll) {
                fRef = max(lastValues, memory);
            } else {
                fRef = zhC;
            }
            // non-monotone line search
            double alpha = 1;
            double ft;
            while (true) {
                along(xk, dk, alpha, xt, n);
                ft = f.valueAndGradient(xt, gt);
                evaluations++;
                if (ft < fBest) {
                    fBest = ft;
                    System.arraycopy(xt, 0, xBest, 0, n);
                }
                if (ft <= fRef + gamma * alpha * gtd) {
                    break;
                }
                if (evaluations >= maxEvaluations) {
                    reason = StopReason.MAX_EVALUATIONS;
                    break outer;
                }
                if (!gll || alpha <= sigma1) {
                    alpha *= 0.5;
                } else {
                    double quadratic = -gtd * alpha * alpha / (2 * (ft - fk - alpha * gtd));
                    alpha = quadratic >= sigma1 && quadratic <= sigma2 * alpha ? quadratic : 0.5 * alpha;
                }
            }
            iterations++;
            double nextLambda = spectralStep(xt, xk, gt, gk, scale, n, lambdaMin, lambdaMax);
            double[] swap = xk;
            xk = xt;
            xt = swap;
            swap = gk;
            gk = gt;
            gt = swap;
            fk = ft;
            lambda = nextLambda;
            if (gll) {
                lastValues[iterations % memory] = fk;
            } else {
                double q = eta * zhQ + 1;
                zhC = (eta * zhQ * zhC + fk) / q;
                zhQ = q;
            }
            pg = projectedGradientNorm(p, xk, gk, null, dk, n);
            bestHistory[iterations % (memory + 1)] = fBest;
            if (relTol > 0 && iterations >= memory && pg > eps) {
                double old = bestHistory[(iterations - memory) % (memory + 1)];
                if (old - fBest <= relTol * Math.abs(old)) {
                    reason = StopReason.RELATIVE_DECREASE;
                    break;
                }
            }
        }
        return new SpgResult(Arrays.copyOf(xBest, n), fBest, iterations, evaluations, reason, lambda);
    }

    // The loops over the variables are small methods of their own: compiled on their own, they spare
    // the JIT several on-stack-replacement compiles of the whole iteration.

    /** {@code out = x − λ D g} (D = I when {@code scale} is null). */
    private static void gradientStep(double[] x, double[] g, double lambda, double[] scale, double[] out, int n) {
        if (scale == null) {
            for (int i = 0; i < n; i++) {
                out[i] = x[i] - lambda * g[i];
            }
        } else {
            for (int i = 0; i < n; i++) {
                out[i] = x[i] - lambda * scale[i] * g[i];
            }
        }
    }

    /** {@code d ← d − x} (the projected point becomes the direction); returns ⟨g, d⟩. */
    private static double differenceAndSlope(double[] d, double[] x, double[] g, int n) {
        double gtd = 0;
        for (int i = 0; i < n; i++) {
            double di = d[i] - x[i];
            d[i] = di;
            gtd += g[i] * di;
        }
        return gtd;
    }

    /** {@code out = x + α d}. */
    private static void along(double[] x, double[] d, double alpha, double[] out, int n) {
        for (int i = 0; i < n; i++) {
            out[i] = x[i] + alpha * d[i];
        }
    }

    /** The largest of the first {@code count} values. */
    private static double max(double[] values, int count) {
        double m = values[0];
        for (int i = 1; i < count; i++) {
            m = Math.max(m, values[i]);
        }
        return m;
    }

    /**
     * The spectral step ⟨s, D⁻¹s⟩/⟨s, y⟩ from s = x_{k+1} − x_k, y = g_{k+1} − g_k, clamped to
     * [λmin, λmax]; λmax when ⟨s, y⟩ ≤ 0.
     */
    private static double spectralStep(double[] xNext, double[] x, double[] gNext, double[] g, double[] scale, int n,
            double lambdaMin, double lambdaMax) {
        double sts = 0;
        double sty = 0;
        for (int i = 0; i < n; i++) {
            double s = xNext[i] - x[i];
            double y = gNext[i] - g[i];
            sts += scale == null ? s * s : s * s / scale[i];
            sty += s * y;
        }
        return sty <= 0 ? lambdaMax : clamp(sts / sty, lambdaMin, lambdaMax);
    }

    /** ‖P(x − D g) − x‖∞ (D = I when {@code scale} is null), using {@code work} as scratch. */
    private static double projectedGradientNorm(Projection p, double[] x, double[] g, double[] scale, double[] work,
            int n) {
        gradientStep(x, g, 1, scale, work, n);
        p.project(work);
        double norm = 0;
        for (int i = 0; i < n; i++) {
            double v = Math.abs(work[i] - x[i]);
            if (!(v <= norm)) {
                norm = v;
            }
        }
        return norm;
    }

    private static double clamp(double v, double lo, double hi) {
        return Math.max(lo, Math.min(hi, v));
    }

    private void allocate(int n) {
        if (n != dimension) {
            dimension = n;
            x = new double[n];
            g = new double[n];
            xTrial = new double[n];
            gTrial = new double[n];
            d = new double[n];
            best = new double[n];
        }
    }
}
