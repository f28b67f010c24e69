package org.retarget.pipeline;

/** Angles in radians. */
final class Angles {
    private static final double TWO_PI = 2 * Math.PI;

    private Angles() {
    }

    /**
     * {@code a} moved by a multiple of 2π into (−π, π]: {@code Math.IEEEremainder(a, 2π)} (then +2π
     * at −π), which within a turn either side, a ∈ (π, 9) or (−9, −π] (9 &lt; 3π, so the
     * nearest multiple is one turn), is a ∓ 2π exactly (Sterbenz: a and 2π within a factor 2), written
     * so without the native call except at ±2π (where the remainder's zero keeps the sign of a).
     */
    static double wrap(double a) {
        if (a > -Math.PI && a <= Math.PI) {
            return a;
        }
        if (a > Math.PI && a < 9 && a != TWO_PI) {
            return a - TWO_PI;
        }
        if (a <= -Math.PI && a > -9 && a != -TWO_PI) {
            return a + TWO_PI;
        }
        double r = Math.IEEEremainder(a, TWO_PI);
        return r <= -Math.PI ? r + TWO_PI : r;
    }
}
