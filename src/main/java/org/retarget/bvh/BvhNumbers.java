package org.retarget.bvh;

/**
 * Decimal numbers as BVH files write them: an optional sign, digits with an optional point
 * ({@code 1.}, {@code .5}), an optional exponent ({@code 1e-05}). No {@code NaN}, no
 * {@code Infinity}, no hexadecimal, no type suffix, no decimal comma.
 */
final class BvhNumbers {
    private static final double[] POWERS_OF_TEN = new double[23];
    private static final long MAX_EXACT = 1L << 53;

    static {
        double p = 1;
        for (int i = 0; i < POWERS_OF_TEN.length; i++) {
            POWERS_OF_TEN[i] = p;
            p *= 10;
        }
    }

    private BvhNumbers() {
    }

    /**
     * Parses {@code s[from, to)}; returns {@code NaN} when it is not a BVH number. Correctly rounded:
     * Clinger's fast path (mantissa below 2^53, power of ten at most 22, both exact doubles, so one
     * IEEE division or multiplication rounds once) and {@link Double#parseDouble} otherwise.
     */
    static double parse(CharSequence s, int from, int to) {
        int i = from;
        boolean negative = false;
        if (i < to && (s.charAt(i) == '-' || s.charAt(i) == '+')) {
            negative = s.charAt(i) == '-';
            i++;
        }
        long mantissa = 0;
        int digits = 0;
        int significant = 0;
        int scale = 0;
        boolean point = false;
        for (; i < to; i++) {
            char c = s.charAt(i);
            if (c >= '0' && c <= '9') {
                digits++;
                if (significant > 0 || c != '0') {
                    significant++;
                }
                if (significant <= 18) {
                    mantissa = mantissa * 10 + (c - '0');
                    if (point) {
                        scale--;
                    }
                } else if (!point) {
                    scale++;
                }
            } else if (c == '.' && !point) {
                point = true;
            } else {
                break;
            }
        }
        if (digits == 0) {
            return Double.NaN;
        }
        int exponent = 0;
        if (i < to && (s.charAt(i) == 'e' || s.charAt(i) == 'E')) {
            i++;
            boolean expNegative = false;
            if (i < to && (s.charAt(i) == '-' || s.charAt(i) == '+')) {
                expNegative = s.charAt(i) == '-';
                i++;
            }
            int expDigits = 0;
            for (; i < to && s.charAt(i) >= '0' && s.charAt(i) <= '9'; i++) {
                if (exponent < 100000) {
                    exponent = exponent * 10 + (s.charAt(i) - '0');
                }
                expDigits++;
            }
            if (expDigits == 0) {
                return Double.NaN;
            }
            if (expNegative) {
                exponent = -exponent;
            }
        }
        if (i != to) {
            return Double.NaN;
        }
        int power = scale + exponent;
        double value;
        if (mantissa < MAX_EXACT && significant <= 18 && power >= -22 && power <= 22) {
            value = power < 0 ? mantissa / POWERS_OF_TEN[-power] : mantissa * POWERS_OF_TEN[power];
        } else {
            value = Double.parseDouble(s.subSequence(from, to).toString());
        }
        return negative ? -value : value;
    }

    /**
     * Decimal places needed to write {@code s[from, to)} back unchanged: digits after the point,
     * minus the exponent.
     */
    static int decimals(CharSequence s, int from, int to) {
        int afterPoint = 0;
        boolean point = false;
        int exponentAt = -1;
        for (int i = from; i < to; i++) {
            char c = s.charAt(i);
            if (c == '.') {
                point = true;
            } else if (c == 'e' || c == 'E') {
                exponentAt = i;
                break;
            } else if (point && c >= '0' && c <= '9') {
                afterPoint++;
            }
        }
        if (exponentAt < 0) {
            return afterPoint;
        }
        int exponent = (int) parse(s, exponentAt + 1, to);
        return Math.max(0, afterPoint - exponent);
    }
}
