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
    /** Where the last token scanned by {@link #parseToken} ended. */
    private int end;

    /** Decimal places needed to write the last parsed number back unchanged (0 if it was not one). */
    int places() {
        return places;
    }

    /** The end (exclusive) of the token last scanned by {@link #parseToken}. */
    int end() {
        return end;
    }

    /** Whether {@code c} ends a token: a byte from 0 to 0x20 (blanks, control characters, line breaks). */
    static boolean isSeparator(byte c) {
        return (c & 0xFF) <= ' ';
    }

    /**
     * Parses the token starting at {@code from} (a non-separator byte) and running to the next
     * separator or {@code limit}; {@link #end()} tells where it ended. Returns {@code NaN} when the
     * token is not a BVH number, infinity when it overflows.
     */
    double parseToken(byte[] s, int from, int limit) {
        int i = from;
        boolean negative = false;
        if (i < limit && (s[i] == '-' || s[i] == '+')) {
            negative = s[i] == '-';
            i++;
        }
        int unsignedFrom = i;
        long mantissa = 0;
        int d;
        int intStart = i;
        while (i < limit && (d = s[i] - '0') >= 0 && d <= 9) {
            mantissa = mantissa * 10 + d;
            i++;
        }
        int digits = i - intStart;
        int fractionDigits = 0;
        if (i < limit && s[i] == '.') {
            i++;
            int fractionStart = i;
            while (i < limit && (d = s[i] - '0') >= 0 && d <= 9) {
                mantissa = mantissa * 10 + d;
                i++;
            }
            fractionDigits = i - fractionStart;
            digits += fractionDigits;
        }
        int exponent = 0;
        boolean ok = digits > 0;
        if (ok && i < limit && (s[i] == 'e' || s[i] == 'E')) {
            i++;
            boolean expNegative = false;
            if (i < limit && (s[i] == '-' || s[i] == '+')) {
                expNegative = s[i] == '-';
                i++;
            }
            int expStart = i;
            while (i < limit && (d = s[i] - '0') >= 0 && d <= 9) {
                if (exponent < EXPONENT_CLAMP) {
                    exponent = exponent * 10 + d;
                }
                i++;
            }
            ok = i > expStart;
            if (expNegative) {
                exponent = -exponent;
            }
        }
        if (!ok || i < limit && !isSeparator(s[i])) {
            while (i < limit && !isSeparator(s[i])) {
                i++;
            }
            end = i;
            places = 0;
            return Double.NaN;
        }
        end = i;
        places = Math.max(0, fractionDigits - exponent);
        int power = exponent - fractionDigits;
        double value;
        if (digits <= 18 && mantissa < MAX_EXACT && power >= -22 && power <= 22) {
            value = power < 0 ? mantissa / POWERS_OF_TEN[-power] : mantissa * POWERS_OF_TEN[power];
        } else {
            // the text is a valid decimal here; the sign is applied below
            value = Double.parseDouble(new String(s, unsignedFrom, i - unsignedFrom, StandardCharsets.ISO_8859_1));
        }
        return negative ? -value : value;
    }

    /**
     * Parses {@code s[from, to)} as one number; returns {@code NaN} when it is not a BVH number
     * (infinity when it overflows). Correctly rounded: Clinger's fast path (at most 18 digits,
     * mantissa below 2^53, power of ten at most 22 in magnitude, so one IEEE division or
     * multiplication of two exact doubles rounds once) and {@link Double#parseDouble} otherwise.
     */
    double parse(byte[] s, int from, int to) {
        if (from >= to || isSeparator(s[from])) {
            places = 0;
            return Double.NaN;
        }
        double v = parseToken(s, from, to);
        if (end != to) {
            places = 0;
            return Double.NaN;
        }
        return v;
    }
}
