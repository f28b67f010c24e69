package org.retarget.pipeline;

/** Angles in radians. */
final class Angles {
    private Angles() {
    }

    /** {@code a} moved by a multiple of 2π into (−π, π]. */
    static double wrap(double a) {
        if (a > -Math.PI && a <= Math.PI) {
            return a;
        }
        double r = Math.IEEEremainder(a, 2 * Math.PI);
        return r <= -Math.PI ? r + 2 * Math.PI : r;
    }
}
