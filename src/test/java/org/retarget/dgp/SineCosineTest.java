package org.retarget.dgp;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class SineCosineTest {

    private static double worstUlps(double[] x) {
        double[] c = new double[x.length];
        double[] s = new double[x.length];
        new SineCosine(x.length).compute(x, x.length, c, s);
        double worst = 0;
        for (int i = 0; i < x.length; i++) {
            // errors in units of ulp(1): the absolute accuracy FK needs (|sin|, |cos| ≤ 1)
            worst = Math.max(worst, Math.abs(c[i] - Math.cos(x[i])) / Math.ulp(1.0));
            worst = Math.max(worst, Math.abs(s[i] - Math.sin(x[i])) / Math.ulp(1.0));
        }
        return worst;
    }

    @Test
    void agreesWithMathOnRandomAngles() {
        Random random = new Random(42);
        for (double range : new double[] {1, 4, 30, 1000, 1e5}) {
            double[] x = new double[100_000];
            for (int i = 0; i < x.length; i++) {
                x[i] = range * (2 * random.nextDouble() - 1);
            }
            double worst = worstUlps(x);
            assertTrue(worst <= 2, "range " + range + ": " + worst + " ulp");
        }
    }

    @Test
    void agreesAtQuadrantBoundariesAndSpecialValues() {
        double[] x = new double[4000 + 6];
        for (int k = -1000; k < 1000; k++) {
            x[2 * (k + 1000)] = k * Math.PI / 4;
            x[2 * (k + 1000) + 1] = Math.nextUp(k * Math.PI / 2);
        }
        x[4000] = 0;
        x[4001] = -0.0;
        x[4002] = 2e5;
        x[4003] = -3e7;
        x[4004] = Double.MIN_VALUE;
        x[4005] = 1e-300;
        assertTrue(worstUlps(x) <= 2, worstUlps(x) + " ulp");
        double[] c = new double[3];
        double[] s = new double[3];
        new SineCosine(3).compute(new double[] {Double.NaN, Double.POSITIVE_INFINITY, Math.PI}, 3, c, s);
        assertTrue(Double.isNaN(c[0]) && Double.isNaN(s[0]) && Double.isNaN(c[1]) && Double.isNaN(s[1]));
        assertEquals(-1, c[2]);
        // near a zero of sin the result is relatively accurate, not merely absolutely
        assertEquals(Math.sin(Math.PI), s[2], 1e-30);
    }
}
