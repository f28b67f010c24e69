package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class StrictArcsTest {
    /** Every branch's values (uniform in [−1, 1], near 0, near ±0.5, ±0.975, ±1) and the special ones: StrictMath's bits. */
    @Test
    void asinAndAcosHaveTheSameBitsAsStrictMath() {
        Random random = new Random(11);
        double[] special = {0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 0.975, -0.975, Math.nextDown(1.0), Math.nextUp(-1.0),
            Math.nextDown(0.5), Math.nextUp(-0.5), 1e-300, -1e-300, Double.MIN_VALUE, 0x1p-27, 0x1p-57, Math.nextUp(0x1p-57),
            1.5, -1.5, Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Math.nextUp(1.0)};
        for (double x : special) {
            check(x);
        }
        double[] centres = {0, 0.5, 0.975, 1, 0x1p-27, 0x1p-57};
        for (int i = 0; i < 400_000; i++) {
            check(random.nextDouble() * 2 - 1);
            double centre = centres[i % centres.length] * (random.nextBoolean() ? 1 : -1);
            check(centre + (random.nextDouble() - 0.5) * Math.scalb(1.0, -random.nextInt(60)));
        }
    }

    private static void check(double x) {
        assertEquals(Double.doubleToLongBits(StrictMath.asin(x)), Double.doubleToLongBits(StrictArcs.asin(x)),
                () -> "asin " + x);
        assertEquals(Double.doubleToLongBits(StrictMath.acos(x)), Double.doubleToLongBits(StrictArcs.acos(x)),
                () -> "acos " + x);
    }

    /**
     * atan2 on every quadrant, each reduction interval of |y/x| (0, 7/16, 11/16, 19/16, 39/16, 2^66),
     * ratios past 2^±60, x = 1 and the zeros, infinities and NaN: StrictMath's bits.
     */
    @Test
    void atan2HasTheSameBitsAsStrictMath() {
        double[] special = {0.0, -0.0, 1.0, -1.0, Double.MIN_VALUE, -Double.MIN_VALUE, Double.MAX_VALUE, 1e-300, 1e300,
            Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, 7.0 / 16, 11.0 / 16, 19.0 / 16, 39.0 / 16, 0x1p66, 0x1p-29};
        for (double y : special) {
            for (double x : special) {
                checkAtan2(y, x);
                checkAtan2(-y, x);
                checkAtan2(y, -x);
            }
        }
        Random random = new Random(13);
        for (int i = 0; i < 400_000; i++) {
            double x = (random.nextDouble() * 2 - 1) * Math.scalb(1.0, random.nextInt(140) - 70);
            double ratio = i % 2 == 0 ? random.nextDouble() * 3 : Math.scalb(random.nextDouble(), random.nextInt(140) - 70);
            checkAtan2((random.nextBoolean() ? 1 : -1) * ratio * Math.abs(x), x);
            checkAtan2(random.nextDouble() * 2 - 1, i % 4 == 0 ? 1.0 : random.nextDouble() * 2 - 1);
        }
    }

    private static void checkAtan2(double y, double x) {
        assertEquals(Double.doubleToLongBits(StrictMath.atan2(y, x)), Double.doubleToLongBits(StrictArcs.atan2(y, x)),
                () -> "atan2 " + y + ", " + x);
    }
}
