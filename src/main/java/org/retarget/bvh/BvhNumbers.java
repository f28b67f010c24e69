package org.retarget.bvh;

import java.nio.charset.StandardCharsets;

/**
 * Decimal numbers as BVH files write them, read from ASCII bytes: an optional sign, digits with an
 * optional point ({@code 1.}, {@code .5}), an optional exponent ({@code 1e-05}, {@code 1E+2}). No
 * {@code NaN}, no {@code Infinity}, no hexadecimal, no type suffix ({@code 1.0f}), no decimal comma.
 *
 * <p>Not thread-safe: an instance keeps the decimal places of the last number parsed.
 */
final class BvhNumbers {
    private static final double[] POWERS_OF_TEN = new double[23];
    private static final long MAX_EXACT = 1L << 53;
    /** Exponents beyond this are clamped while reading (the value is 0 or infinite anyway). */
    private static final int EXPONENT_CLAMP = 100_000;

    static {
        double p = 1;
        for (int i = 0; i < POWERS_OF_TEN.length; i++) {
            POWERS_OF_TEN[i] = p;
            p *= 10;
        }
    }

    /** Decimal places of the last number parsed: digits after the point minus the exponent, ≥ 0. */
    private int places;

    /** Decimal places needed to write the last parsed number back unchanged (0 if it was not one). */
    int places() {
        return places;
    }

    /**
     * Parses {@code s[from, to)}; returns {@code NaN} when it is not a BVH number (infinity when it
     * overflows). Correctly rounded: Clinger's fast path (at most 18 significant digits, mantissa
     * below 2^53, power of ten at most 22 in magnitude, so one IEEE division or multiplication of
     * two exact doubles rounds once) and {@link Double#parseDouble} otherwise.
     */
    double parse(byte[] s, int from, int to) {
        places = 0;
        int i = from;
        boolean negative = false;
        if (i < to && (s[i] == '-' || s[i] == '+')) {
            negative = s[i] == '-';
            i++;
        }
        int unsignedFrom = i;
        long mantissa = 0;
        int digits = 0;
        int significant = 0;
        int scale = 0;
        int afterPoint = 0;
        boolean point = false;
        for (; i < to; i++) {
            int c = s[i];
            if (c >= '0' && c <= '9') {
                digits++;
                if (point) {
                    afterPoint++;
                }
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
        if (i < to && (s[i] == 'e' || s[i] == 'E')) {
            i++;
            boolean expNegative = false;
            if (i < to && (s[i] == '-' || s[i] == '+')) {
                expNegative = s[i] == '-';
                i++;
            }
            int expDigits = 0;
            for (; i < to && s[i] >= '0' && s[i] <= '9'; i++) {
                if (exponent < EXPONENT_CLAMP) {
                    exponent = exponent * 10 + (s[i] - '0');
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
        places = Math.max(0, afterPoint - exponent);
        int power = scale + exponent;
        double value;
        if (significant <= 18 && mantissa < MAX_EXACT && power >= -22 && power <= 22) {
            value = power < 0 ? mantissa / POWERS_OF_TEN[-power] : mantissa * POWERS_OF_TEN[power];
        } else if (mantissa == 0) {
            value = 0;
        } else {
            // the text is a valid decimal here; the sign is applied below
            value = Double.parseDouble(new String(s, unsignedFrom, to - unsignedFrom, StandardCharsets.ISO_8859_1));
        }
        return negative ? -value : value;
    }
}
