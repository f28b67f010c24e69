package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class AnglesTest {
    /** wrap is Math.IEEEremainder(a, 2π), then +2π at −π, bit for bit: at random within ±30 and at the bounds. */
    @Test
    void wrapIsTheRemainderBitForBit() {
        double twoPi = 2 * Math.PI;
        double[] special = {0.0, -0.0, Math.PI, -Math.PI, twoPi, -twoPi, 9, -9, 3 * Math.PI, -3 * Math.PI,
            Math.nextUp(Math.PI), Math.nextDown(-Math.PI), Math.nextDown(9), Math.nextUp(-9), Math.nextUp(twoPi),
            Math.nextDown(-twoPi), Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, 1e300, -1e300};
        Random random = new Random(5);
        for (int i = 0; i < 2_000_000 + special.length; i++) {
            double a = i < special.length ? special[i] : (random.nextDouble() - 0.5) * (i % 2 == 0 ? 20 : 60);
            double r = Math.IEEEremainder(a, twoPi);
            double expected = r <= -Math.PI ? r + twoPi : r;
            assertEquals(Double.doubleToRawLongBits(expected), Double.doubleToRawLongBits(Angles.wrap(a)), "wrap " + a);
        }
    }
}
