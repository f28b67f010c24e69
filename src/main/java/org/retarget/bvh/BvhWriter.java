package org.retarget.bvh;

import java.io.IOException;
import java.io.Writer;
import java.math.BigDecimal;
import java.math.RoundingMode;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Writes a motion as BVH: hierarchy, names, vertex order, channel lists and frame time as they are
 * in the model, tab-indented, LF line ends, numbers with a point ({@code Locale.ROOT}) and never in
 * exponent form. Rotations are written in degrees with {@code decimals} places, trailing zeros
 * dropped; offsets and the frame time with the fewest digits that read back to the same double.
 */
public final class BvhWriter {
    /** The most decimal places a value is written with. */
    public static final int MAX_DECIMALS = 15;
    /** Decimal places used when nothing better is known (CMU files carry 4 to 6). */
    public static final int DEFAULT_DECIMALS = 6;

    private static final long[] POWERS = new long[MAX_DECIMALS + 1];
    private static final double EXACT_LIMIT = 9.0e15;

    static {
        long p = 1;
        for (int i = 0; i <= MAX_DECIMALS; i++) {
            POWERS[i] = p;
            p *= 10;
        }
    }

    private final int decimals;

    private BvhWriter(int decimals) {
        this.decimals = decimals;
    }

    /** A writer with {@code decimals} places (0 to {@link #MAX_DECIMALS}) for motion values. */
    public static BvhWriter withDecimals(int decimals) {
        if (decimals < 0 || decimals > MAX_DECIMALS) {
            throw new IllegalArgumentException("decimals must be in 0.." + MAX_DECIMALS + ", was " + decimals);
        }
        return new BvhWriter(decimals);
    }

    public int decimals() {
        return decimals;
    }

    /** Writes {@code motion} to {@code out}; the caller closes {@code out}. */
    public void write(Motion motion, Writer out) throws IOException {
        Skeleton s = motion.skeleton();
        StringBuilder b = new StringBuilder(1 << 16);
        b.append("HIERARCHY\n");
        for (int v = 0; v < s.vertexCount(); v++) {
            if (s.parent(v) < 0) {
                writeVertex(s, v, 0, b);
            }
        }
        b.append("MOTION\n");
        b.append("Frames: ").append(motion.frameCount()).append('\n');
        b.append("Frame Time: ").append(plain(motion.frameTimeSeconds())).append('\n');
        out.append(b);
        b.setLength(0);
        int columns = s.channelCount();
        boolean[] rotation = new boolean[columns];
        for (int v = 0; v < s.vertexCount(); v++) {
            for (int k = 0; k < s.channelCount(v); k++) {
                rotation[s.channelStart(v) + k] = s.channel(v, k).isRotation();
            }
        }
        double[] row = new double[columns];
        for (int t = 0; t < motion.frameCount(); t++) {
            motion.copyFrame(t, row);
            for (int c = 0; c < columns; c++) {
                if (c > 0) {
                    b.append(' ');
                }
                appendFixed(b, rotation[c] ? Math.toDegrees(row[c]) : row[c], decimals);
            }
            b.append('\n');
            if (b.length() > (1 << 16)) {
                out.append(b);
                b.setLength(0);
            }
        }
        out.append(b);
    }

    private static void writeVertex(Skeleton s, int v, int depth, StringBuilder b) {
        String indent = "\t".repeat(depth);
        if (s.isEndSite(v)) {
            b.append(indent).append("End Site\n");
        } else {
            b.append(indent).append(s.parent(v) < 0 ? "ROOT " : "JOINT ").append(s.name(v)).append('\n');
        }
        b.append(indent).append("{\n");
        b.append(indent).append("\tOFFSET ").append(plain(s.offset(v, 0))).append(' ')
                .append(plain(s.offset(v, 1))).append(' ').append(plain(s.offset(v, 2))).append('\n');
        if (!s.isEndSite(v)) {
            b.append(indent).append("\tCHANNELS ").append(s.channelCount(v));
            for (int k = 0; k < s.channelCount(v); k++) {
                b.append(' ').append(s.channel(v, k).bvhName());
            }
            b.append('\n');
        }
        for (int k = 0; k < s.childCount(v); k++) {
            writeVertex(s, s.child(v, k), depth + 1, b);
        }
        b.append(indent).append("}\n");
    }

    /** The shortest decimal that reads back as {@code x}, without exponent and without ".0". */
    static String plain(double x) {
        if (x == 0) {
            return "0";
        }
        String s = BigDecimal.valueOf(x).toPlainString();
        if (s.indexOf('.') >= 0) {
            int end = s.length();
            while (s.charAt(end - 1) == '0') {
                end--;
            }
            if (s.charAt(end - 1) == '.') {
                end--;
            }
            s = s.substring(0, end);
        }
        return s;
    }

    /** Appends {@code x} rounded half-up to {@code decimals} places, trailing zeros dropped. */
    static void appendFixed(StringBuilder b, double x, int decimals) {
        double scaled = Math.abs(x) * POWERS[decimals];
        if (!(scaled < EXACT_LIMIT)) {
            String s = new BigDecimal(x).setScale(decimals, RoundingMode.HALF_EVEN).stripTrailingZeros().toPlainString();
            b.append(s.equals("-0") ? "0" : s);
            return;
        }
        long units = Math.round(scaled);
        if (units == 0) {
            b.append('0');
            return;
        }
        if (x < 0) {
            b.append('-');
        }
        long whole = units / POWERS[decimals];
        long fraction = units % POWERS[decimals];
        b.append(whole);
        if (fraction != 0) {
            int places = decimals;
            while (fraction % 10 == 0) {
                fraction /= 10;
                places--;
            }
            b.append('.');
            String digits = Long.toString(fraction);
            for (int k = digits.length(); k < places; k++) {
                b.append('0');
            }
            b.append(digits);
        }
    }
}
