package org.retarget.dgp;

/**
 * Sine and cosine of many angles at once, for the forward kinematics of {@link Stress}: four short
 * straight loops over arrays, which HotSpot's C2 compiles to SIMD code, instead of two calls of
 * {@link Math#sin} / {@link Math#cos} per angle (the gain: {@code scripts/bench Stress}, docs/dgp.md).
 *
 * <p>Method (fdlibm's): k = round(x·2/π) by adding and subtracting 1.5·2^52; the reduced angle
 * r = x − k·π/2 ∈ [−π/4, π/4] with π/2 split into three parts (33 + 33 + 53 bits, so k·part is exact
 * for |k| &lt; 2^20 and r is right to about an ulp); sin r and cos r by fdlibm's minimax kernels
 * (__kernel_sin, __kernel_cos, without their tail term); the quadrant m = k − 4·round(k/4) ∈ {−2, …, 2}
 * swaps and negates them through exact multiplications by 0 and ±1, so no loop has a branch. Angles
 * with |x| &gt; 10^5, and non-finite ones, are redone with {@code Math}. Agrees with {@code Math}
 * within 2 ulp of 1 (tested; 1 ulp seen).
 *
 * <p>Holds scratch arrays; not thread-safe.
 */
final class SineCosine {
    private static final double SHIFT = 0x1.8p52;
    private static final double TWO_OVER_PI = 6.36619772367581382433e-01;
    private static final double PIO2_1 = 1.57079632673412561417e+00;
    private static final double PIO2_2 = 6.07710050630396597660e-11;
    private static final double PIO2_2T = 2.02226624879595063154e-21;
    private static final double S1 = -1.66666666666666324348e-01;
    private static final double S2 = 8.33333333332248946124e-03;
    private static final double S3 = -1.98412698298579493134e-04;
    private static final double S4 = 2.75573137070700676789e-06;
    private static final double S5 = -2.50507602534068634195e-08;
    private static final double S6 = 1.58969099521155010221e-10;
    private static final double C1 = 4.16666666666666019037e-02;
    private static final double C2 = -1.38888888888741095749e-03;
    private static final double C3 = 2.48015872894767294178e-05;
    private static final double C4 = -2.75573143513906633035e-07;
    private static final double C5 = 2.08757232129817482790e-09;
    private static final double C6 = -1.13596475577881948265e-11;
    private static final double LIMIT = 1e5;

    private final double[] reduced;
    private final double[] quadrant;

    /** Scratch for up to {@code capacity} angles. */
    SineCosine(int capacity) {
        this.reduced = new double[capacity];
        this.quadrant = new double[capacity];
    }

    /** {@code cos[i] = cos(x[i])}, {@code sin[i] = sin(x[i])} for {@code i < n} (n ≤ capacity). */
    void compute(double[] x, int n, double[] cos, double[] sin) {
        // a method per loop: a cold run compiles each small loop on its own instead of the whole
        // method once per loop on the stack (docs/dgp.md, "The JIT in a cold run")
        reduce(x, n, reduced, quadrant);
        sines(reduced, n, sin);
        cosines(reduced, n, cos);
        turn(quadrant, n, sin, cos);
        large(x, n, cos, sin);
    }

    /** k = round(x·2/π), the quadrant m = k − 4·round(k/4) and r = x − k·π/2. */
    private static void reduce(double[] x, int n, double[] r, double[] m) {
        for (int i = 0; i < n; i++) {
            double a = x[i];
            double k = (a * TWO_OVER_PI + SHIFT) - SHIFT;
            m[i] = k - 4 * ((k * 0.25 + SHIFT) - SHIFT);
            r[i] = ((a - k * PIO2_1) - k * PIO2_2) - k * PIO2_2T;
        }
    }

    private static void sines(double[] r, int n, double[] sin) {
        for (int i = 0; i < n; i++) {
            double ri = r[i];
            double z = ri * ri;
            double p = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
            sin[i] = ri + z * ri * (S1 + z * p);
        }
    }

    private static void cosines(double[] r, int n, double[] cos) {
        for (int i = 0; i < n; i++) {
            double ri = r[i];
            double z = ri * ri;
            double p = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
            cos[i] = 1 - (0.5 * z - z * p);
        }
    }

    /** The quadrant's swap and signs, through exact multiplications by 0 and ±1. */
    private static void turn(double[] m, int n, double[] sin, double[] cos) {
        for (int i = 0; i < n; i++) {
            double q = m[i];
            double abs = Math.abs(q);
            double swap = 1 - Math.abs(1 - abs);   // 1 in quadrants ±1, else 0
            double keep = 1 - swap;
            double half = (abs - swap) * 0.5;      // 1 in quadrant ±2, else 0
            double s = sin[i];
            double c = cos[i];
            sin[i] = (1 - 2 * half - swap * (1 - q)) * (s * keep + c * swap);
            cos[i] = (1 - 2 * half - swap * (1 + q)) * (c * keep + s * swap);
        }
    }

    /** Angles beyond the reduction's range, and non-finite ones, with {@code Math}. */
    private static void large(double[] x, int n, double[] cos, double[] sin) {
        for (int i = 0; i < n; i++) {
            if (!(Math.abs(x[i]) <= LIMIT)) {
                cos[i] = Math.cos(x[i]);
                sin[i] = Math.sin(x[i]);
            }
        }
    }
}
