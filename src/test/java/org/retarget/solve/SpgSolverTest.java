package org.retarget.solve;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.OptionalDouble;
import java.util.Random;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.api.Test;

class SpgSolverTest {

    /** Counts calls and remembers every value it returned. */
    private static final class Recording implements Objective {
        private final Objective inner;
        final List<Double> values = new ArrayList<>();

        Recording(Objective inner) {
            this.inner = inner;
        }

        @Override
        public double valueAndGradient(double[] x, double[] g) {
            double v = inner.valueAndGradient(x, g);
            values.add(v);
            return v;
        }
    }

    private static SpgOptions options(NonMonotoneRule rule) {
        return SpgOptions.defaults().withRule(rule).withMaxIterations(20000).withMaxEvaluations(100000);
    }

    /** f = Σ w_i (x_i − c_i)², weights over four decades: the minimiser over a box is clamp(c). */
    @ParameterizedTest
    @EnumSource(NonMonotoneRule.class)
    void separableQuadraticOnBoxReachesTheClampedCentre(NonMonotoneRule rule) {
        int n = 20;
        Random random = new Random(1);
        double[] w = new double[n];
        double[] c = new double[n];
        double[] lo = new double[n];
        double[] hi = new double[n];
        for (int i = 0; i < n; i++) {
            w[i] = Math.pow(10, 4.0 * i / (n - 1));
            c[i] = 4 * random.nextDouble() - 2;
            lo[i] = -1;
            hi[i] = 1;
        }
        Objective f = (x, g) -> {
            double v = 0;
            for (int i = 0; i < n; i++) {
                double r = x[i] - c[i];
                v += w[i] * r * r;
                g[i] = 2 * w[i] * r;
            }
            return v;
        };
        Recording rec = new Recording(f);
        SpgResult result = new SpgSolver(options(rule).withProjectedGradientTolerance(1e-10))
                .minimize(rec, BoxProjection.of(lo, hi), new double[n], OptionalDouble.empty());
        assertEquals(StopReason.PROJECTED_GRADIENT, result.stopReason());
        int active = 0;
        // The result is the best point by value; f ≈ 10 here, so its rounding (~1e-15) cannot tell
        // apart points within sqrt(1e-15 · 10 / w_i) ≈ 1e-7 of the optimum in the w = 1 component.
        double fOpt = 0;
        for (int i = 0; i < n; i++) {
            double expected = Math.max(-1, Math.min(1, c[i]));
            fOpt += w[i] * (expected - c[i]) * (expected - c[i]);
        }
        assertTrue(result.value() <= fOpt * (1 + 1e-14), result.value() + " above the optimum " + fOpt);
        for (int i = 0; i < n; i++) {
            double expected = Math.max(-1, Math.min(1, c[i]));
            assertEquals(expected, result.x()[i], 1e-6, "component " + i);
            if (Math.abs(c[i]) > 1) {
                active++;
            }
        }
        assertTrue(active >= 3, "the test needs active bounds, had " + active);
        assertEquals(rec.values.size(), result.evaluations());
    }

    /**
     * A coupled quadratic ½xᵀAx − bᵀx on a box, A tridiagonal (2, −1): the unconstrained minimiser
     * violates the box, so the answer is checked by its KKT conditions component by component.
     */
    @ParameterizedTest
    @EnumSource(NonMonotoneRule.class)
    void coupledQuadraticOnBoxSatisfiesKkt(NonMonotoneRule rule) {
        int n = 30;
        double[] b = new double[n];
        for (int i = 0; i < n; i++) {
            b[i] = Math.sin(i) * 0.5;
        }
        Objective f = (x, g) -> {
            double v = 0;
            for (int i = 0; i < n; i++) {
                double ax = 2 * x[i] - (i > 0 ? x[i - 1] : 0) - (i < n - 1 ? x[i + 1] : 0);
                g[i] = ax - b[i];
                v += 0.5 * x[i] * ax - b[i] * x[i];
            }
            return v;
        };
        double[] lo = new double[n];
        double[] hi = new double[n];
        java.util.Arrays.fill(lo, -0.5);
        java.util.Arrays.fill(hi, 0.5);
        SpgResult r = new SpgSolver(options(rule).withProjectedGradientTolerance(1e-9))
                .minimize(f, BoxProjection.of(lo, hi), new double[n], OptionalDouble.empty());
        assertEquals(StopReason.PROJECTED_GRADIENT, r.stopReason());
        // the best point by value: within rounding of f of the point that passed the 1e-9 test
        double[] g = new double[n];
        f.valueAndGradient(r.x(), g);
        int atBound = 0;
        for (int i = 0; i < n; i++) {
            double xi = r.x()[i];
            if (xi <= -0.5 + 1e-9) {
                assertTrue(g[i] >= -1e-6, "lower bound " + i + " needs g >= 0, was " + g[i]);
                atBound++;
            } else if (xi >= 0.5 - 1e-9) {
                assertTrue(g[i] <= 1e-6, "upper bound " + i + " needs g <= 0, was " + g[i]);
                atBound++;
            } else {
                assertEquals(0, g[i], 1e-6, "free component " + i);
            }
        }
        assertTrue(atBound > 0, "the box must be active");
    }

    private static double rosenbrock(double[] x, double[] g) {
        double v = 0;
        java.util.Arrays.fill(g, 0);
        for (int i = 0; i + 1 < x.length; i++) {
            double a = x[i + 1] - x[i] * x[i];
            double b = 1 - x[i];
            v += 100 * a * a + b * b;
            g[i] += -400 * a * x[i] - 2 * b;
            g[i + 1] += 200 * a;
        }
        return v;
    }

    @ParameterizedTest
    @EnumSource(NonMonotoneRule.class)
    void rosenbrockReachesOnes(NonMonotoneRule rule) {
        double[] x0 = {-1.2, 1, -1.2, 1, -1.2, 1};
        Recording rec = new Recording(SpgSolverTest::rosenbrock);
        SpgResult r = new SpgSolver(options(rule).withProjectedGradientTolerance(1e-8))
                .minimize(rec, BoxProjection.unbounded(x0.length), x0, OptionalDouble.empty());
        assertEquals(StopReason.PROJECTED_GRADIENT, r.stopReason());
        for (double xi : r.x()) {
            assertEquals(1, xi, 1e-6);
        }
        assertEquals(rec.values.size(), r.evaluations());
        assertTrue(r.value() < 1e-12, "value " + r.value());
    }

    /** Rosenbrock with x_0 ≤ 0.5: the minimiser is (0.5, 0.25) (then x_1 = x_0² exactly). */
    @Test
    void rosenbrockWithActiveBound() {
        SpgResult r = new SpgSolver(options(NonMonotoneRule.GLL).withProjectedGradientTolerance(1e-10))
                .minimize(SpgSolverTest::rosenbrock, BoxProjection.of(new double[] {-5, -5}, new double[] {0.5, 5}),
                        new double[] {-1.2, 1}, OptionalDouble.empty());
        assertEquals(0.5, r.x()[0], 1e-12);
        assertEquals(0.25, r.x()[1], 1e-8);
    }

    /**
     * Six points in the plane from all 15 pairwise distances, stress Σ (‖p_i − p_j‖ − δ_ij)², point 0
     * pinned at the origin and point 1 on the positive x axis by the box (removes the rigid
     * motions); a start near the truth must find the configuration itself (up to the reflection).
     */
    @ParameterizedTest
    @EnumSource(NonMonotoneRule.class)
    void exactDistanceProblemRecoversTheConfiguration(NonMonotoneRule rule) {
        double[] truth = {0, 0, 2, 0, 1, 1.5, -0.5, 2, 2.5, 2.2, 1.2, -1.1};
        int m = truth.length / 2;
        double[] delta = new double[m * m];
        for (int i = 0; i < m; i++) {
            for (int j = 0; j < m; j++) {
                delta[i * m + j] = Math.hypot(truth[2 * i] - truth[2 * j], truth[2 * i + 1] - truth[2 * j + 1]);
            }
        }
        Objective stress = (x, g) -> {
            java.util.Arrays.fill(g, 0);
            double v = 0;
            for (int i = 0; i < m; i++) {
                for (int j = i + 1; j < m; j++) {
                    double dx = x[2 * i] - x[2 * j];
                    double dy = x[2 * i + 1] - x[2 * j + 1];
                    double d = Math.hypot(dx, dy);
                    double r = d - delta[i * m + j];
                    v += r * r;
                    double c = d > 0 ? 2 * r / d : 0;
                    g[2 * i] += c * dx;
                    g[2 * i + 1] += c * dy;
                    g[2 * j] -= c * dx;
                    g[2 * j + 1] -= c * dy;
                }
            }
            return v;
        };
        double[] lo = new double[2 * m];
        double[] hi = new double[2 * m];
        java.util.Arrays.fill(lo, -10);
        java.util.Arrays.fill(hi, 10);
        lo[0] = hi[0] = lo[1] = hi[1] = 0;
        lo[3] = hi[3] = 0;
        lo[2] = 0;
        Random random = new Random(7);
        double[] x0 = truth.clone();
        for (int i = 0; i < x0.length; i++) {
            x0[i] += 0.3 * (random.nextDouble() - 0.5);
        }
        SpgResult r = new SpgSolver(options(rule).withProjectedGradientTolerance(1e-10))
                .minimize(stress, BoxProjection.of(lo, hi), x0, OptionalDouble.empty());
        assertTrue(r.value() < 1e-16, "stress " + r.value());
        assertArrayEquals(truth, r.x(), 1e-7);
    }

    /** f = ½x²: λ0 = 1/‖x0‖∞ = 1/2 halves x, then the spectral step 1 is exact. */
    @Test
    void spectralStartAndCarryOverAreExact() {
        Objective half = (x, g) -> {
            g[0] = x[0];
            return 0.5 * x[0] * x[0];
        };
        SpgSolver solver = new SpgSolver(SpgOptions.defaults().withProjectedGradientTolerance(0));
        SpgResult fresh = solver.minimize(half, BoxProjection.unbounded(1), new double[] {2}, OptionalDouble.empty());
        assertEquals(StopReason.PROJECTED_GRADIENT, fresh.stopReason());
        assertEquals(2, fresh.iterations());
        assertEquals(3, fresh.evaluations());
        assertEquals(0, fresh.x()[0]);
        assertEquals(1, fresh.lastSpectralStep());
        SpgResult carried = solver.minimize(half, BoxProjection.unbounded(1), new double[] {2}, OptionalDouble.of(1.0));
        assertEquals(1, carried.iterations());
        assertEquals(2, carried.evaluations());
        assertEquals(0, carried.x()[0]);
    }

    @Test
    void maxIterationsStopsAfterExactlyThatMany() {
        Recording rec = new Recording(SpgSolverTest::rosenbrock);
        SpgResult r = new SpgSolver(SpgOptions.defaults().withMaxIterations(3))
                .minimize(rec, BoxProjection.unbounded(2), new double[] {-1.2, 1}, OptionalDouble.empty());
        assertEquals(StopReason.MAX_ITERATIONS, r.stopReason());
        assertEquals(3, r.iterations());
        assertEquals(rec.values.size(), r.evaluations());
    }

    @ParameterizedTest
    @EnumSource(NonMonotoneRule.class)
    void maxEvaluationsIsNeverExceeded(NonMonotoneRule rule) {
        for (int limit = 1; limit <= 12; limit++) {
            Recording rec = new Recording(SpgSolverTest::rosenbrock);
            SpgResult r = new SpgSolver(SpgOptions.defaults().withRule(rule).withMaxEvaluations(limit))
                    .minimize(rec, BoxProjection.unbounded(2), new double[] {-1.2, 1}, OptionalDouble.empty());
            assertEquals(StopReason.MAX_EVALUATIONS, r.stopReason(), "limit " + limit);
            assertEquals(limit, r.evaluations());
            assertEquals(limit, rec.values.size());
        }
    }

    /** A nearly flat function: the best value cannot fall by 1e-3 (relative) in M iterations. */
    @Test
    void relativeDecreaseStopsAfterMemoryIterations() {
        Objective flat = (x, g) -> {
            g[0] = 4e-12 * x[0] * x[0] * x[0];
            return 1 + 1e-12 * x[0] * x[0] * x[0] * x[0];
        };
        SpgResult r = new SpgSolver(SpgOptions.defaults().withProjectedGradientTolerance(0)
                .withRelativeDecreaseTolerance(1e-3).withMemory(7))
                .minimize(flat, BoxProjection.of(new double[] {-100}, new double[] {100}), new double[] {50}, OptionalDouble.of(1e3));
        assertEquals(StopReason.RELATIVE_DECREASE, r.stopReason());
        assertEquals(7, r.iterations());
        SpgResult off = new SpgSolver(SpgOptions.defaults().withProjectedGradientTolerance(0).withMaxIterations(40))
                .minimize(flat, BoxProjection.of(new double[] {-100}, new double[] {100}), new double[] {50}, OptionalDouble.of(1e3));
        assertTrue(off.stopReason() != StopReason.RELATIVE_DECREASE);
    }

    /**
     * A non-monotone run ends on a point above the best one it saw; the result must be the best
     * evaluated point with its value.
     */
    @ParameterizedTest
    @EnumSource(NonMonotoneRule.class)
    void returnsTheBestPointSeen(NonMonotoneRule rule) {
        boolean sawNonMonotoneEnd = false;
        for (int iterations = 5; iterations <= 40; iterations++) {
            Recording rec = new Recording(SpgSolverTest::rosenbrock);
            SpgResult r = new SpgSolver(SpgOptions.defaults().withRule(rule).withMaxIterations(iterations))
                    .minimize(rec, BoxProjection.unbounded(2), new double[] {-1.2, 1}, OptionalDouble.empty());
            double min = rec.values.stream().mapToDouble(Double::doubleValue).min().orElseThrow();
            assertEquals(min, r.value(), 0.0);
            assertEquals(min, rosenbrock(r.x(), new double[2]), 0.0);
            if (rec.values.get(rec.values.size() - 1) > min) {
                sawNonMonotoneEnd = true;
            }
        }
        assertTrue(sawNonMonotoneEnd, "no run ended above its best point; the test shows nothing");
    }

    /** f = c + Σ w_i (x_i − 1)², w over four decades, unconstrained; with its gradient. */
    private static Objective illConditioned(int n, double c) {
        return (x, g) -> {
            double v = c;
            for (int i = 0; i < n; i++) {
                double w = Math.pow(10, 4.0 * i / (n - 1));
                double r = x[i] - 1;
                v += w * r * r;
                g[i] = 2 * w * r;
            }
            return v;
        };
    }

    /**
     * The step-decrease test stops when −⟨g, d⟩ ≤ τ|f|: at the stop the first-order decrease of the
     * next step is that small, and one iteration earlier it was not (so the stop came no later
     * than the test allowed); a smaller τ takes more evaluations and ends lower.
     */
    @Test
    void stepDecreaseStopsOnceTheNextStepGainsLittle() {
        int n = 12;
        double[] start = new double[n];
        SpgOptions loose = SpgOptions.defaults().withStepDecreaseTolerance(1e-3);
        Recording rec = new Recording(illConditioned(n, 1));
        SpgResult r = new SpgSolver(loose).minimize(rec, BoxProjection.unbounded(n), start, OptionalDouble.empty());
        assertEquals(StopReason.STEP_DECREASE, r.stopReason());
        assertTrue(r.iterations() >= 1, "without a carried step the test waits one iteration");
        SpgResult one = new SpgSolver(loose.withMaxIterations(r.iterations() - 1))
                .minimize(illConditioned(n, 1), BoxProjection.unbounded(n), start, OptionalDouble.empty());
        assertEquals(StopReason.MAX_ITERATIONS, one.stopReason(), "the test did not pass one iteration earlier");
        SpgResult tight = new SpgSolver(loose.withStepDecreaseTolerance(1e-9))
                .minimize(illConditioned(n, 1), BoxProjection.unbounded(n), start, OptionalDouble.empty());
        assertTrue(tight.evaluations() > r.evaluations(), tight.evaluations() + " vs " + r.evaluations());
        assertTrue(tight.value() < r.value());
        assertTrue(r.value() - 1 < 1e-2 * 10000, "far from the start's value: " + r.value());
    }

    /**
     * With a carried spectral step the test is made before the first step: a start at the
     * minimiser's neighbourhood costs one evaluation; the floor stops where the relative test
     * alone would not (a value of 0 at the minimiser).
     */
    @Test
    void carriedStepAndFloorStopAtTheFirstEvaluation() {
        int n = 6;
        double[] near = new double[n];
        java.util.Arrays.fill(near, 1 + 1e-6);
        SpgOptions o = SpgOptions.defaults().withStepDecreaseTolerance(1e-3).withStepDecreaseFloor(1e-6);
        SpgResult carried = new SpgSolver(o).minimize(illConditioned(n, 0), BoxProjection.unbounded(n), near, OptionalDouble.of(1e-4));
        assertEquals(StopReason.STEP_DECREASE, carried.stopReason());
        assertEquals(1, carried.evaluations());
        assertEquals(0, carried.iterations());
        SpgResult noFloor = new SpgSolver(o.withStepDecreaseFloor(0))
                .minimize(illConditioned(n, 0), BoxProjection.unbounded(n), near, OptionalDouble.of(1e-4));
        assertTrue(noFloor.evaluations() > 1, "f → 0: the relative test alone goes on");
    }

    /**
     * Preconditioned SPG with D = the inverse Hessian diagonal solves a diagonal quadratic over four
     * decades in a couple of iterations; the unscaled method needs many more; on a box the scaled
     * direction is clamped like the unscaled one.
     */
    @Test
    void diagonalScalingSolvesAnIllConditionedQuadraticAtOnce() {
        int n = 12;
        double[] scale = new double[n];
        for (int i = 0; i < n; i++) {
            scale[i] = 1 / (2 * Math.pow(10, 4.0 * i / (n - 1)));
        }
        SpgOptions o = SpgOptions.defaults().withProjectedGradientTolerance(1e-10);
        double[] start = new double[n];
        SpgResult scaled = new SpgSolver(o).minimize(illConditioned(n, 0), BoxProjection.unbounded(n), start,
                OptionalDouble.empty(), scale);
        SpgResult plain = new SpgSolver(o).minimize(illConditioned(n, 0), BoxProjection.unbounded(n), start,
                OptionalDouble.empty(), null);
        assertEquals(StopReason.PROJECTED_GRADIENT, scaled.stopReason());
        assertTrue(scaled.iterations() <= 3, "scaled: " + scaled.iterations());
        assertTrue(plain.iterations() > 5 * scaled.iterations(), "plain: " + plain.iterations());
        for (int i = 0; i < n; i++) {
            assertEquals(1, scaled.x()[i], 1e-9);
        }
        double[] lo = new double[n];
        double[] hi = new double[n];
        java.util.Arrays.fill(lo, -1);
        java.util.Arrays.fill(hi, 0.5);
        SpgResult boxed = new SpgSolver(o).minimize(illConditioned(n, 0), BoxProjection.of(lo, hi), start,
                OptionalDouble.empty(), scale);
        for (int i = 0; i < n; i++) {
            assertEquals(0.5, boxed.x()[i], 1e-12, "component " + i);
        }
        assertThrows(IllegalArgumentException.class, () -> new SpgSolver(o).minimize(illConditioned(n, 0),
                BoxProjection.unbounded(n), start, OptionalDouble.empty(), new double[n - 1]));
    }

    @Test
    void startIsProjectedAndNotChanged() {
        double[] x0 = {5, -5};
        SpgResult r = new SpgSolver(SpgOptions.defaults().withMaxIterations(0))
                .minimize(SpgSolverTest::rosenbrock, BoxProjection.of(new double[] {-1, -1}, new double[] {1, 1}),
                        x0, OptionalDouble.empty());
        assertArrayEquals(new double[] {1, -1}, r.x());
        assertArrayEquals(new double[] {5, -5}, x0);
        assertEquals(1, r.evaluations());
        assertEquals(StopReason.MAX_ITERATIONS, r.stopReason());
    }

    /** Trial points where f is NaN (outside its domain) are rejected by the line search. */
    @ParameterizedTest
    @EnumSource(NonMonotoneRule.class)
    void nanTrialPointsAreRejected(NonMonotoneRule rule) {
        // f = (x − 0.9)² on x < 1, NaN beyond: a full spectral step overshoots into the NaN region
        Objective f = (x, g) -> {
            if (x[0] >= 1) {
                g[0] = Double.NaN;
                return Double.NaN;
            }
            g[0] = 2 * (x[0] - 0.9);
            return (x[0] - 0.9) * (x[0] - 0.9);
        };
        SpgResult r = new SpgSolver(SpgOptions.defaults().withRule(rule).withProjectedGradientTolerance(1e-12))
                .minimize(f, BoxProjection.of(new double[] {-10}, new double[] {10}), new double[] {-5}, OptionalDouble.of(100.0));
        assertEquals(StopReason.PROJECTED_GRADIENT, r.stopReason());
        assertEquals(0.9, r.x()[0], 1e-9);
    }

    @Test
    void nonFiniteStartIsAnError() {
        Objective f = (x, g) -> Double.POSITIVE_INFINITY;
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> new SpgSolver(SpgOptions.defaults())
                .minimize(f, BoxProjection.unbounded(1), new double[] {0}, OptionalDouble.empty()));
        assertEquals("the objective is not finite at the start point: Infinity", e.getMessage());
    }

    @Test
    void badSettingsAreRejectedWithTheirValue() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> SpgOptions.defaults().withMemory(0));
        assertEquals("memory must be >= 1, was 0", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> SpgOptions.defaults().withSigmas(0.9, 0.1));
        assertThrows(IllegalArgumentException.class,
                () -> BoxProjection.of(new double[] {1}, new double[] {0}));
    }
}
