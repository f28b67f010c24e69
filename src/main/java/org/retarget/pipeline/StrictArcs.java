package org.retarget.pipeline;

/**
 * asin, acos and atan2 with the results of {@link StrictMath}'s bit for bit (any NaN for a NaN;
 * so of {@link Math}'s, which call them on Java 17): the algorithms of fdlibm 5.3 (e_asin.c, e_acos.c, e_atan2.c,
 * s_atan.c), which StrictMath specifies, in Java arithmetic. Java 17 runs StrictMath's as native
 * code, asin and acos about 160 ns a call against some 15 ns here (docs/dgp.md); the same bits are
 * tested on every branch.
 *
 * <p>From fdlibm: Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved. Developed at
 * SunSoft, a Sun Microsystems, Inc. business. Permission to use, copy, modify, and distribute this
 * software is freely granted, provided that this notice is preserved.
 */
final class StrictArcs {
    private static final double PI = 3.14159265358979311600e+00;
    private static final double PIO2_HI = 1.57079632679489655800e+00;
    private static final double PIO2_LO = 6.12323399573676603587e-17;
    private static final double PIO4_HI = 7.85398163397448278999e-01;
    // asin(x) = x + x³ R(x²) on [−0.5, 0.5], R = P / Q
    private static final double PS0 = 1.66666666666666657415e-01;
    private static final double PS1 = -3.25565818622400915405e-01;
    private static final double PS2 = 2.01212532134862925881e-01;
    private static final double PS3 = -4.00555345006794114027e-02;
    private static final double PS4 = 7.91534994289814532176e-04;
    private static final double PS5 = 3.47933107596021167570e-05;
    private static final double QS1 = -2.40339491173441421878e+00;
    private static final double QS2 = 2.02094576023350569471e+00;
    private static final double QS3 = -6.88283971605453293030e-01;
    private static final double QS4 = 7.70381505559019352791e-02;

    private static final double TINY = 1.0e-300;
    private static final double PI_LO = 1.2246467991473531772E-16;
    private static final double PI_O_4 = 7.8539816339744827900E-01;
    /** atan(0.5), atan(1), atan(1.5), atan(∞), each a high and a low part. */
    private static final double[] ATAN_HI = {4.63647609000806093515e-01, 7.85398163397448278999e-01,
        9.82793723247329054082e-01, 1.57079632679489655800e+00};
    private static final double[] ATAN_LO = {2.26987774529616870924e-17, 3.06161699786838301793e-17,
        1.39033110312309984516e-17, 6.12323399573676603587e-17};
    /** atan(x) = x − x Σ aT_i x^(2i+2) on [−7/16, 7/16]. */
    private static final double[] AT = {3.33333333333329318027e-01, -1.99999999998764832476e-01,
        1.42857142725034663711e-01, -1.11111104054623557880e-01, 9.09088713343650656196e-02,
        -7.69187620504482999495e-02, 6.66107313738753120669e-02, -5.83357013379057348645e-02,
        4.97687799461593236017e-02, -3.65315727442169155270e-02, 1.62858201153657823623e-02};

    private StrictArcs() {
    }

    /** R's numerator times t: P(t), t = x². */
    private static double p(double t) {
        return t * (PS0 + t * (PS1 + t * (PS2 + t * (PS3 + t * (PS4 + t * PS5)))));
    }

    /** R's denominator: Q(t), t = x². */
    private static double q(double t) {
        return 1 + t * (QS1 + t * (QS2 + t * (QS3 + t * QS4)));
    }

    /** The high 32 bits of x as an int. */
    private static int high(double x) {
        return (int) (Double.doubleToRawLongBits(x) >>> 32);
    }

    /** x with its low 32 bits cleared. */
    private static double highPart(double x) {
        return Double.longBitsToDouble(Double.doubleToRawLongBits(x) & 0xffffffff00000000L);
    }

    /**
     * StrictMath.asin(x): x + x³ R(x²) for |x| &lt; 0.5; beyond, π/2 − 2 asin(√((1 − |x|)/2)) with
     * s = √((1 − |x|)/2) split into a high part and its remainder below 0.975.
     */
    static double asin(double x) {
        int hx = high(x);
        int ix = hx & 0x7fffffff;
        if (ix >= 0x3ff00000) {
            if (((ix - 0x3ff00000) | (int) Double.doubleToRawLongBits(x)) == 0) {
                return x * PIO2_HI + x * PIO2_LO;
            }
            return (x - x) / (x - x);
        }
        if (ix < 0x3fe00000) {
            if (ix < 0x3e400000) {
                return x;
            }
            double t = x * x;
            return x + x * (p(t) / q(t));
        }
        double t = (1 - Math.abs(x)) * 0.5;
        double p = p(t);
        double q = q(t);
        double s = Math.sqrt(t);
        double result;
        if (ix >= 0x3FEF3333) {
            result = PIO2_HI - (2.0 * (s + s * (p / q)) - PIO2_LO);
        } else {
            double w = highPart(s);
            double c = (t - w * w) / (s + w);
            double r = p / q;
            double pp = 2.0 * s * r - (PIO2_LO - 2.0 * c);
            double qq = PIO4_HI - 2.0 * w;
            result = PIO4_HI - (pp - qq);
        }
        return hx > 0 ? result : -result;
    }

    /**
     * StrictMath.acos(x): π/2 − (x + x³ R(x²)) for |x| &lt; 0.5; beyond, π − 2 asin(√((1 + x)/2))
     * below −0.5 and 2 asin(√((1 − x)/2)) above 0.5 (√ split into a high part and its remainder).
     */
    static double acos(double x) {
        int hx = high(x);
        int ix = hx & 0x7fffffff;
        if (ix >= 0x3ff00000) {
            if (((ix - 0x3ff00000) | (int) Double.doubleToRawLongBits(x)) == 0) {
                return hx > 0 ? 0.0 : PI + 2.0 * PIO2_LO;
            }
            return (x - x) / (x - x);
        }
        if (ix < 0x3fe00000) {
            if (ix <= 0x3c600000) {
                return PIO2_HI + PIO2_LO;
            }
            double z = x * x;
            double r = p(z) / q(z);
            return PIO2_HI - (x - (PIO2_LO - x * r));
        }
        if (hx < 0) {
            double z = (1 + x) * 0.5;
            double r = p(z) / q(z);
            double s = Math.sqrt(z);
            double w = r * s - PIO2_LO;
            return PI - 2.0 * (s + w);
        }
        double z = (1 - x) * 0.5;
        double s = Math.sqrt(z);
        double df = highPart(s);
        double c = (z - df * df) / (s + df);
        double r = p(z) / q(z);
        double w = r * s + c;
        return 2.0 * (df + w);
    }

    /**
     * StrictMath.atan(x): reduced to |x| &lt; 7/16 through atan(x) = atan(c) + atan((x − c)/(1 + c x)),
     * c = 0.5, 1, 1.5 or ∞ by |x|, then the odd polynomial.
     */
    static double atan(double x) {
        int hx = high(x);
        int ix = hx & 0x7fffffff;
        int id;
        if (ix >= 0x44100000) {
            if (ix > 0x7ff00000 || ix == 0x7ff00000 && (int) Double.doubleToRawLongBits(x) != 0) {
                return x + x;
            }
            return hx > 0 ? ATAN_HI[3] + ATAN_LO[3] : -ATAN_HI[3] - ATAN_LO[3];
        }
        if (ix < 0x3fdc0000) {
            if (ix < 0x3e200000) {
                return x;
            }
            id = -1;
        } else {
            x = Math.abs(x);
            if (ix < 0x3ff30000) {
                if (ix < 0x3fe60000) {
                    id = 0;
                    x = (2.0 * x - 1) / (2.0 + x);
                } else {
                    id = 1;
                    x = (x - 1) / (x + 1);
                }
            } else if (ix < 0x40038000) {
                id = 2;
                x = (x - 1.5) / (1 + 1.5 * x);
            } else {
                id = 3;
                x = -1.0 / x;
            }
        }
        double z = x * x;
        double w = z * z;
        double s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
        double s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
        if (id < 0) {
            return x - x * (s1 + s2);
        }
        z = ATAN_HI[id] - ((x * (s1 + s2) - ATAN_LO[id]) - x);
        return hx < 0 ? -z : z;
    }

    /** StrictMath.atan2(y, x): the special cases of zeros, infinities and NaN, else atan(|y/x|) put in its quadrant. */
    static double atan2(double y, double x) {
        long bx = Double.doubleToRawLongBits(x);
        long by = Double.doubleToRawLongBits(y);
        int hx = (int) (bx >>> 32);
        int ix = hx & 0x7fffffff;
        int lx = (int) bx;
        int hy = (int) (by >>> 32);
        int iy = hy & 0x7fffffff;
        int ly = (int) by;
        if ((ix | ((lx | -lx) >>> 31)) > 0x7ff00000 || (iy | ((ly | -ly) >>> 31)) > 0x7ff00000) {
            return x + y;
        }
        if (((hx - 0x3ff00000) | lx) == 0) {
            return atan(y);
        }
        // 2 sign(x) + sign(y)
        int m = ((hy >> 31) & 1) | ((hx >> 30) & 2);
        if ((iy | ly) == 0) {
            switch (m) {
                case 0:
                case 1:
                    return y;
                case 2:
                    return PI + TINY;
                default:
                    return -PI - TINY;
            }
        }
        if ((ix | lx) == 0) {
            return hy < 0 ? -PIO2_HI - TINY : PIO2_HI + TINY;
        }
        if (ix == 0x7ff00000) {
            if (iy == 0x7ff00000) {
                switch (m) {
                    case 0:
                        return PI_O_4 + TINY;
                    case 1:
                        return -PI_O_4 - TINY;
                    case 2:
                        return 3.0 * PI_O_4 + TINY;
                    default:
                        return -3.0 * PI_O_4 - TINY;
                }
            }
            switch (m) {
                case 0:
                    return 0.0;
                case 1:
                    return -0.0;
                case 2:
                    return PI + TINY;
                default:
                    return -PI - TINY;
            }
        }
        if (iy == 0x7ff00000) {
            return hy < 0 ? -PIO2_HI - TINY : PIO2_HI + TINY;
        }
        int k = (iy - ix) >> 20;
        double z;
        if (k > 60) {
            z = PIO2_HI + 0.5 * PI_LO;
        } else if (hx < 0 && k < -60) {
            z = 0.0;
        } else {
            z = atan(Math.abs(y / x));
        }
        switch (m) {
            case 0:
                return z;
            case 1:
                return -z;
            case 2:
                return PI - (z - PI_LO);
            default:
                return (z - PI_LO) - PI;
        }
    }
}
