package org.retarget.bvh;

import java.io.IOException;
import java.io.OutputStream;
import java.io.Writer;
import java.math.BigDecimal;
import java.math.RoundingMode;
import java.nio.charset.StandardCharsets;
import java.util.Locale;
import java.util.function.Consumer;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Writes a motion as BVH: hierarchy, names, vertex order, channel lists and frame time as they are
 * in the model, tab-indented, LF line ends, numbers with a point and never in exponent form
 * (independent of the default locale, as {@link java.util.Locale#ROOT} would write them).
 *
 * <p>Motion values (rotations in degrees) are written rounded to at most {@code decimals} places,
 * trailing zeros dropped, and never with more digits than the shortest decimal that reads back as
 * the same double. With the reader's {@link BvhFile#valueDecimals()} (or more) every value read
 * from a file reads back as the identical double, rotations included: a rotation is stored in
 * radians, and the writer picks, among the few doubles next to {@code toDegrees(r)}, one whose
 * {@code Math.toRadians} is exactly {@code r} again (the reader's conversion), preferring the
 * shortest text. Offsets and the frame time are written with the shortest decimal that reads back
 * as the same double. Negative zero is written {@code -0}.
 *
 * <p>{@link #keeping(BvhFile)}: a value the source file wrote with an exponent ({@code 1.5e-20})
 * that is unchanged (the same double at the same frame and column, on the same tree) is written
 * with its own text; changed values follow the grid. With the file's
 * {@link BvhFile#plainDecimals()} places, every unchanged value then comes out as its own text
 * (plain values in their shortest form).
 *
 * <p>A joint whose position channels the reader added to its OFFSET
 * ({@link Skeleton#positionsAddedToOffset}, {@link PositionReading#ADD}) has them written less its
 * OFFSET where they then read back, under {@link PositionReading#AUTO}, as added (near 0 in every
 * frame): a round trip writes them as they were read. Where they would not (the output moved the
 * joint away from its OFFSET), they are written as its translation, replacing the OFFSET, which
 * {@code AUTO} reads so; {@link #warningsTo} is told. Either way the file reads back, by default, as
 * the motion written. It is told too of a joint whose translation, written so, is itself near 0
 * against its OFFSET, which {@code AUTO} would read as added (only {@link PositionReading#REPLACE}
 * reads it back as written). Written for an explicit reading ({@link #readBackBy}), the channels are
 * written as marked, as that reading reads them back; {@link #warningsTo} is told of the joints that
 * {@code AUTO} would read otherwise.
 */
public final class BvhWriter {
    /**
     * The most decimal places a value is written with: enough for every double in plain notation
     * (the smallest subnormal, 4.9e-324, has 324 zeros after the point and 17 significant digits).
     */
    public static final int MAX_DECIMALS = 340;
    /**
     * How the warning about joints written with a translation near 0 against their OFFSET ends:
     * {@link PositionReading#AUTO} reads them back as added.
     */
    public static final String READ_BACK_ADDED = "the default reading adds them to the OFFSET";
    /**
     * How the warning about joints written for an explicit reading ({@link #readBackBy}) that
     * {@link PositionReading#AUTO} reads otherwise ends.
     */
    public static final String READ_OTHERWISE_BY_DEFAULT = "the default reading reads them otherwise";
    /** Decimal places used when nothing better is known (CMU files carry 4 to 6). */
    public static final int DEFAULT_DECIMALS = 6;

    private static final long[] POWERS = new long[19];
    private static final double[] POWERS_OF_TEN = new double[23];
    /**
     * Below this many units of the last place a value is written by rounding {@code |x|·10^p}
     * to a long: the p-place grid is then coarser than 8 ulps of x, so the rounding absorbs the
     * error of the degree conversion and of the multiplication.
     */
    private static final double CLEAN_LIMIT = 0x1p49;
    /**
     * Room kept free in the output buffer for one value and a line break: more than the longest
     * text a value can get (a plain double has at most 17 significant digits and 309 whole or 324
     * leading zero digits; rounding adds at most MAX_DECIMALS places to 17 whole digits).
     */
    private static final int SLACK = 1024;
    /** Size of the row buffer handed to the output in one piece. */
    private static final int CHUNK = 1 << 16;
    /** The tens and the ones digit of 0 to 99. */
    private static final byte[] TENS = new byte[100];
    private static final byte[] ONES = new byte[100];

    static {
        for (int i = 0; i < 100; i++) {
            TENS[i] = (byte) ('0' + i / 10);
            ONES[i] = (byte) ('0' + i % 10);
        }
    }

    /** Below this a long count of units is an exact double. */
    private static final double EXACT_LIMIT = 0x1p53;

    static {
        long p = 1;
        for (int i = 0; i < POWERS.length; i++) {
            POWERS[i] = p;
            p *= 10;
        }
        double d = 1;
        for (int i = 0; i < POWERS_OF_TEN.length; i++) {
            POWERS_OF_TEN[i] = d;
            d *= 10;
        }
    }

    private final int decimals;
    /** The file whose exponent-form values are kept where unchanged, or null. */
    private final BvhFile source;
    /** Told how position channels are written where that is not as the model marks them. */
    private final Consumer<String> warnings;
    /** The reading the output is written for. */
    private final PositionReading reading;

    private BvhWriter(int decimals, BvhFile source, Consumer<String> warnings, PositionReading reading) {
        this.decimals = decimals;
        this.source = source;
        this.warnings = warnings;
        this.reading = reading;
    }

    /** A writer with {@code decimals} places (0 to {@link #MAX_DECIMALS}) for motion values. */
    public static BvhWriter withDecimals(int decimals) {
        if (decimals < 0 || decimals > MAX_DECIMALS) {
            throw new IllegalArgumentException("decimals must be in 0.." + MAX_DECIMALS + ", was " + decimals);
        }
        return new BvhWriter(decimals, null, w -> { }, PositionReading.AUTO);
    }

    /**
     * This writer, writing the values that {@code file} wrote with an exponent with their own text
     * where the motion written has them unchanged.
     */
    public BvhWriter keeping(BvhFile file) {
        return new BvhWriter(decimals, file, warnings, reading);
    }

    /**
     * This writer, telling {@code sink} (one sentence per write, at most two) where position channels
     * below a root are written otherwise than the model marks them, or read back otherwise by default.
     */
    public BvhWriter warningsTo(Consumer<String> sink) {
        return new BvhWriter(decimals, source, sink, reading);
    }

    /**
     * This writer, writing for {@code reading} (by default {@link PositionReading#AUTO}): under
     * {@code REPLACE} and {@code ADD} the joints' position channels are written as the model marks
     * them, which that reading reads back so; only {@code AUTO}'s output is checked and changed
     * (class comment).
     */
    public BvhWriter readBackBy(PositionReading reading) {
        return new BvhWriter(decimals, source, warnings, reading);
    }

    public int decimals() {
        return decimals;
    }

    /** Writes {@code motion} to {@code out}; the caller closes {@code out}. */
    public void write(Motion motion, Writer out) throws IOException {
        out.append(header(motion));
        char[] chars = new char[CHUNK];
        writeRows(motion, (bytes, length) -> {
            // the rows are ASCII
            for (int i = 0; i < length; i++) {
                chars[i] = (char) bytes[i];
            }
            out.write(chars, 0, length);
        });
    }

    /**
     * Writes {@code motion} to {@code out} as UTF-8 (names may be non-ASCII, everything else is
     * ASCII); the caller closes {@code out}. The same text as {@link #write(Motion, Writer)}, without
     * the character encoding step.
     */
    public void write(Motion motion, OutputStream out) throws IOException {
        out.write(header(motion).getBytes(StandardCharsets.UTF_8));
        writeRows(motion, (bytes, length) -> out.write(bytes, 0, length));
    }

    /** Receives chunks of the written rows. */
    @FunctionalInterface
    private interface Chunks {
        void accept(byte[] bytes, int length) throws IOException;
    }

    private static String header(Motion motion) {
        Skeleton s = motion.skeleton();
        StringBuilder b = new StringBuilder(1 << 12);
        b.append("HIERARCHY\n");
        for (int v = 0; v < s.vertexCount(); v++) {
            if (s.parent(v) < 0) {
                writeVertex(s, v, b);
            }
        }
        b.append("MOTION\n");
        b.append("Frames: ").append(motion.frameCount()).append('\n');
        b.append("Frame Time: ").append(plain(motion.frameTimeSeconds())).append('\n');
        return b.toString();
    }

    private void writeRows(Motion motion, Chunks out) throws IOException {
        Skeleton s = motion.skeleton();
        int columns = s.channelCount();
        boolean sameSource = source != null && source.motion().frameCount() == motion.frameCount()
                && source.motion().skeleton().sameTopology(s);
        Values values = new Values(motion, sameSource);
        ExponentValues kept = values.kept;
        double[] row = new double[columns];
        byte[] buf = new byte[CHUNK];
        int len = 0;
        int next = 0;
        for (int t = 0; t < motion.frameCount(); t++) {
            motion.copyFrame(t, row);
            for (int c = 0; c < columns; c++) {
                if (len > buf.length - SLACK) {
                    out.accept(buf, len);
                    len = 0;
                }
                if (c > 0) {
                    buf[len++] = ' ';
                }
                int position = t * columns + c;
                while (next < kept.count() && kept.position(next) < position) {
                    next++;
                }
                len = values.put(buf, len, t, c, row[c], next < kept.count() && kept.position(next) == position
                        ? next : -1);
            }
            if (len > buf.length - SLACK) {
                out.accept(buf, len);
                len = 0;
            }
            buf[len++] = '\n';
        }
        out.accept(buf, len);
    }

    /**
     * How one motion's values are written: per column the OFFSET component its values are written
     * less (0 but on the position columns written added to the OFFSET, class comment), and, from the
     * source kept ({@link #keeping}), the text of each unchanged value written with an exponent and
     * the file's own value of each unchanged one read as added (where the source wrote that column
     * in the same form, less the same OFFSET component).
     */
    private final class Values {
        final ExponentValues kept;
        private final AddedPositions read;
        private final boolean[] rotation;
        private final double[] subtracted;
        /** Per column, what the source's values of it were written less; null without a source kept. */
        private final double[] sourceSubtracted;
        private final Motion motion;
        private final BvhNumbers numbers = new BvhNumbers();
        private final byte[] scratch = new byte[SLACK];

        Values(Motion motion, boolean sameSource) {
            this.motion = motion;
            Skeleton s = motion.skeleton();
            int columns = s.channelCount();
            kept = sameSource ? source.exponentValues() : ExponentValues.NONE;
            read = sameSource ? source.addedPositions() : AddedPositions.NONE;
            rotation = new boolean[columns];
            subtracted = new double[columns];
            sourceSubtracted = sameSource ? new double[columns] : null;
            for (int v = 0; v < s.vertexCount(); v++) {
                for (int k = 0; k < s.channelCount(v); k++) {
                    rotation[s.channelStart(v) + k] = s.channel(v, k).isRotation();
                }
                if (sameSource) {
                    Skeleton from = source.motion().skeleton();
                    setSubtracted(from, v, from.positionsAddedToOffset(v), sourceSubtracted);
                }
            }
            int frames = motion.frameCount();
            int movedOff = 0;
            int firstMovedOff = -1;
            int nearZero = 0;
            int firstNearZero = -1;
            int otherwise = 0;
            int firstOtherwise = -1;
            for (int v = 0; v < s.vertexCount(); v++) {
                if (s.parent(v) < 0 || !PositionReading.hasPosition(s, v)) {
                    continue;
                }
                boolean added = s.positionsAddedToOffset(v);
                setSubtracted(s, v, added, subtracted);
                boolean checked = reading == PositionReading.AUTO && frames > 0;
                if (checked && added && !readsBackAsAdded(s, v, frames)) {
                    added = false;
                    setSubtracted(s, v, false, subtracted);
                    movedOff++;
                    firstMovedOff = firstMovedOff < 0 ? v : firstMovedOff;
                }
                if (checked && !added && readsBackAsAdded(s, v, frames)) {
                    nearZero++;
                    firstNearZero = firstNearZero < 0 ? v : firstNearZero;
                }
                if (reading != PositionReading.AUTO && frames > 0 && added != readsBackAsAdded(s, v, frames)) {
                    otherwise++;
                    firstOtherwise = firstOtherwise < 0 ? v : firstOtherwise;
                }
            }
            if (movedOff > 0) {
                warnings.accept(String.format(Locale.ROOT, "%s whose position channels were read as added to the"
                        + " OFFSET (%s) %s them written as the translation, replacing the OFFSET, as the output"
                        + " moves %s off the OFFSET: read back by default as written, but readers that add the"
                        + " channels to the OFFSET (MakeHuman, three.js) place %s elsewhere", joints(movedOff),
                        named(s, firstMovedOff, movedOff), movedOff == 1 ? "has" : "have",
                        movedOff == 1 ? "it" : "them", movedOff == 1 ? "it" : "them"));
            }
            if (nearZero > 0) {
                warnings.accept(String.format(Locale.ROOT, "%s (%s) %s position channels near 0 in every"
                        + " frame against a non-zero OFFSET, written as the translation; %s", joints(nearZero),
                        named(s, firstNearZero, nearZero), nearZero == 1 ? "has" : "have", READ_BACK_ADDED));
            }
            if (otherwise > 0) {
                warnings.accept(String.format(Locale.ROOT, "%s (%s) %s position channels written for the %s"
                        + " reading, as read; %s", joints(otherwise), named(s, firstOtherwise, otherwise),
                        otherwise == 1 ? "has" : "have", reading,
                        READ_OTHERWISE_BY_DEFAULT));
            }
        }

        private static String joints(int count) {
            return count + (count == 1 ? " joint" : " joints") + " below the root";
        }

        /** {@code first}'s name, with "first" where it is one of {@code count} joints. */
        private static String named(Skeleton s, int first, int count) {
            return s.name(first) + (count == 1 ? "" : " first");
        }

        /** Sets {@code into} at {@code v}'s position columns to its OFFSET's components ({@code added}) or 0. */
        private static void setSubtracted(Skeleton s, int v, boolean added, double[] into) {
            for (int k = 0; k < s.channelCount(v); k++) {
                Channel ch = s.channel(v, k);
                if (!ch.isRotation()) {
                    into[s.channelStart(v) + k] = added ? s.offset(v, ch.axis()) : 0;
                }
            }
        }

        /**
         * Puts the value of frame {@code t}, column {@code c}, {@code x} in the model, at
         * {@code buf[at]}; {@code k} the index of the source's exponent text there, or −1. Returns the
         * new end.
         */
        int put(byte[] buf, int at, int t, int c, double x, int k) {
            if (k >= 0 && unchanged(t, c, x)) {
                return kept.putText(k, buf, at);
            }
            if (read.has(c) && unchanged(t, c, x)) {
                return putValue(buf, at, read.value(t, c), false, decimals);
            }
            return putValue(buf, at, x - subtracted[c], rotation[c], decimals);
        }

        /**
         * Whether {@link PositionReading#AUTO} reads {@code v}'s position channels, as now written,
         * as added: decided on the values before rounding unless the rounding to {@link #decimals}
         * places (at most half a unit of the last place per value) could move their ratio across
         * {@link PositionReading#NEAR_ZERO}, and there on the values the written texts read back as.
         */
        private boolean readsBackAsAdded(Skeleton s, int v, int frames) {
            double offset = Math.sqrt(PositionReading.offsetSquared(s, v));
            if (!(offset > 0)) {
                // an OFFSET of 0 there: never read as added
                return false;
            }
            double unrounded = PositionReading.largestRatio(s, v, frames, this::unrounded);
            // sqrt(3) half units of the last place, and some slack for the ratio's own rounding
            double reach = 0.9 * Math.pow(10, -decimals) / offset + 1e-9 * PositionReading.NEAR_ZERO;
            if (Double.isNaN(reach) || Math.abs(unrounded - PositionReading.NEAR_ZERO) <= reach) {
                return PositionReading.readsAsAdded(s, v, frames, this::readBack);
            }
            return unrounded <= PositionReading.NEAR_ZERO;
        }

        /** The value written at frame {@code t}, position column {@code c}, before it is rounded. */
        private double unrounded(int t, int c) {
            double x = motion.value(t, c);
            return read.has(c) && unchanged(t, c, x) ? read.value(t, c) : x - subtracted[c];
        }

        /** The value the reader reads back at frame {@code t}, position column {@code c}, as now written. */
        private double readBack(int t, int c) {
            int end = put(scratch, 0, t, c, motion.value(t, c), kept.indexOf(t * motion.skeleton().channelCount() + c));
            return numbers.parse(scratch, 0, end);
        }

        /** Whether {@code x} is the source's value at frame {@code t}, column {@code c}, written in the source's form. */
        private boolean unchanged(int t, int c, double x) {
            return Double.doubleToRawLongBits(subtracted[c]) == Double.doubleToRawLongBits(sourceSubtracted[c])
                    && Double.doubleToRawLongBits(x) == Double.doubleToRawLongBits(source.motion().value(t, c));
        }
    }

    /** Writes the tree under root {@code root} depth-first, without recursion. */
    private static void writeVertex(Skeleton s, int root, StringBuilder b) {
        // a stack of (vertex, next child to visit)
        int[] vertex = new int[s.vertexCount() + 1];
        int[] nextChild = new int[s.vertexCount() + 1];
        int depth = 0;
        vertex[0] = root;
        nextChild[0] = -1;
        while (depth >= 0) {
            int v = vertex[depth];
            if (nextChild[depth] == -1) {
                openVertex(s, v, depth, b);
                nextChild[depth] = 0;
            }
            if (nextChild[depth] < s.childCount(v)) {
                int child = s.child(v, nextChild[depth]++);
                depth++;
                vertex[depth] = child;
                nextChild[depth] = -1;
            } else {
                indent(b, depth).append("}\n");
                depth--;
            }
        }
    }

    private static void openVertex(Skeleton s, int v, int depth, StringBuilder b) {
        if (s.isEndSite(v)) {
            indent(b, depth).append("End Site\n");
        } else {
            indent(b, depth).append(s.parent(v) < 0 ? "ROOT " : "JOINT ").append(s.name(v)).append('\n');
        }
        indent(b, depth).append("{\n");
        indent(b, depth + 1).append("OFFSET ").append(plain(s.offset(v, 0))).append(' ')
                .append(plain(s.offset(v, 1))).append(' ').append(plain(s.offset(v, 2))).append('\n');
        if (!s.isEndSite(v)) {
            indent(b, depth + 1).append("CHANNELS ").append(s.channelCount(v));
            for (int k = 0; k < s.channelCount(v); k++) {
                b.append(' ').append(s.channel(v, k).bvhName());
            }
            b.append('\n');
        }
    }

    private static StringBuilder indent(StringBuilder b, int depth) {
        for (int i = 0; i < depth; i++) {
            b.append('\t');
        }
        return b;
    }

    /**
     * The digits of {@link Double#toString} — a decimal that reads back as {@code x}, the shortest
     * one for every value of a BVH file's range (Java 17 writes a digit more for some values beyond
     * 1e6 or below 1e-6) — with its exponent written out and without ".0", as
     * {@code BigDecimal.valueOf(x).toPlainString()} writes it.
     */
    static String plain(double x) {
        if (x == 0) {
            return isNegativeZero(x) ? "-0" : "0";
        }
        if (!Double.isFinite(x)) {
            throw new NumberFormatException("Infinite or NaN");
        }
        String text = Double.toString(x);
        int e = text.indexOf('E');
        return stripZeros(e < 0 ? text : withoutExponent(text, e));
    }

    /** {@code [-]d.ddd} times 10 to the power after {@code text[e] = 'E'}, in positional notation. */
    private static String withoutExponent(String text, int e) {
        int from = text.charAt(0) == '-' ? 1 : 0;
        int point = text.indexOf('.');
        String digits = text.substring(from, point) + text.substring(point + 1, e);
        int pointAt = point - from + Integer.parseInt(text.substring(e + 1));
        StringBuilder b = new StringBuilder(text.length() + Math.abs(pointAt) + 2).append(text, 0, from);
        if (pointAt <= 0) {
            b.append("0.").append("0".repeat(-pointAt)).append(digits);
        } else if (pointAt >= digits.length()) {
            b.append(digits).append("0".repeat(pointAt - digits.length()));
        } else {
            b.append(digits, 0, pointAt).append('.').append(digits, pointAt, digits.length());
        }
        return b.toString();
    }

    private static boolean isNegativeZero(double x) {
        return Double.doubleToRawLongBits(x) == Long.MIN_VALUE;
    }

    private static String stripZeros(String s) {
        if (s.indexOf('.') < 0) {
            return s;
        }
        int end = s.length();
        while (s.charAt(end - 1) == '0') {
            end--;
        }
        if (s.charAt(end - 1) == '.') {
            end--;
        }
        return s.substring(0, end);
    }

    /**
     * Appends one motion value: {@code stored} is in radians for a rotation (written in degrees),
     * in file units otherwise.
     *
     * <p>Fast path: {@code |x|} rounded to {@code units} of the finest grid {@code 10^-q} (q at
     * most {@code decimals} and 22) on which {@code units < 2^53}. Then {@code units / 10^q} is
     * exactly the correctly rounded double the reader makes of that text (Clinger's fast path), so
     * whether the text reads back as {@code stored} is checked without parsing. If the requested
     * grid itself is coarser than 8 ulps of x ({@code units < 2^49}) no check is needed: rounding
     * to it recovers any decimal of at most {@code decimals} places that x was read from (the
     * degree conversion moves x by at most one ulp). Otherwise, when no neighbour of {@code units}
     * reads back, the shortest decimal of the right double is written (slow, rare: values with 16
     * or more significant digits, or beyond 10^-22).
     */
    static void appendValue(StringBuilder b, double stored, boolean rotation, int decimals) {
        byte[] tmp = new byte[SLACK];
        b.append(new String(tmp, 0, putValue(tmp, 0, stored, rotation, decimals), StandardCharsets.ISO_8859_1));
    }

    /** Puts one motion value (see {@link #appendValue}) at {@code buf[at]}; returns the new end. */
    private static int putValue(byte[] buf, int at, double stored, boolean rotation, int decimals) {
        if (stored == 0) {
            return put(buf, at, isNegativeZero(stored) ? "-0" : "0");
        }
        double x = rotation ? Math.toDegrees(stored) : stored;
        double magnitude = Math.abs(x);
        int q = Math.min(decimals, POWERS_OF_TEN.length - 1);
        while (q > 0 && magnitude * POWERS_OF_TEN[q] >= EXACT_LIMIT) {
            q--;
        }
        double scaled = magnitude * POWERS_OF_TEN[q];
        if (scaled < EXACT_LIMIT) {
            long units = Math.round(scaled);
            if (q == decimals && scaled < CLEAN_LIMIT) {
                return putUnits(buf, at, x < 0, units, q);
            }
            // the fewest places that read back (a value read from a file: its own text, not the
            // degree conversion's neighbour 7.292039999999999 of 7.29204)
            for (int p = 0; p <= q; p++) {
                long u = Math.round(magnitude * POWERS_OF_TEN[p]);
                if (readsBackAs(u, p, x < 0, stored, rotation)) {
                    return putUnits(buf, at, x < 0, u, p);
                }
            }
            for (long u = units - 1; u <= units + 1; u++) {
                if (u >= 0 && readsBackAs(u, q, x < 0, stored, rotation)) {
                    return putUnits(buf, at, x < 0, u, q);
                }
            }
        }
        if (!Double.isFinite(x)) {
            throw new IllegalArgumentException("cannot write a motion value of " + x);
        }
        if (rotation) {
            x = degreesReadingBackAs(stored, x);
        }
        String shortest = plain(x);
        int point = shortest.indexOf('.');
        if (point >= 0 && shortest.length() - point - 1 > decimals) {
            // fewer places than the value needs were asked for
            String rounded = stripZeros(new BigDecimal(x).setScale(decimals, RoundingMode.HALF_EVEN).toPlainString());
            return put(buf, at, rounded.equals("-0") ? "0" : rounded);
        }
        return put(buf, at, shortest);
    }

    /** Puts an ASCII text. */
    private static int put(byte[] buf, int at, String text) {
        for (int i = 0; i < text.length(); i++) {
            buf[at + i] = (byte) text.charAt(i);
        }
        return at + text.length();
    }

    /** Whether the text {@code ±units·10^-q} reads back (in radians for a rotation) as {@code stored}. */
    private static boolean readsBackAs(long units, int q, boolean negative, double stored, boolean rotation) {
        double v = units / POWERS_OF_TEN[q];
        if (negative) {
            v = -v;
        }
        return (rotation ? Math.toRadians(v) : v) == stored;
    }

    /**
     * Among {@code degrees} and its neighbours up to three ulps away, the double whose
     * {@code Math.toRadians} is exactly {@code radians} and whose shortest decimal is shortest;
     * {@code degrees} itself when none is (the value was not read from a file).
     */
    static double degreesReadingBackAs(double radians, double degrees) {
        double best = degrees;
        int bestLength = Math.toRadians(degrees) == radians ? plain(degrees).length() : Integer.MAX_VALUE;
        double up = degrees;
        double down = degrees;
        for (int k = 1; k <= 3; k++) {
            up = Math.nextUp(up);
            down = Math.nextDown(down);
            for (double c : new double[] {up, down}) {
                if (Math.toRadians(c) == radians) {
                    int length = plain(c).length();
                    if (length < bestLength) {
                        best = c;
                        bestLength = length;
                    }
                }
            }
        }
        return best;
    }

    /**
     * Puts {@code ±units·10^-decimals} at {@code buf[at]}, trailing zeros dropped; returns the
     * new end. {@code units < 2^53}.
     */
    private static int putUnits(byte[] buf, int at, boolean negative, long units, int decimals) {
        if (units == 0) {
            buf[at] = '0';
            return at + 1;
        }
        int places = decimals;
        while (places > 0 && units % 10 == 0) {
            units /= 10;
            places--;
        }
        int digits = 1;
        while (digits < POWERS.length && units >= POWERS[digits]) {
            digits++;
        }
        int wholeDigits = digits - places;
        if (negative) {
            buf[at++] = '-';
        }
        int end = at + Math.max(wholeDigits, 1) + (places > 0 ? places + 1 : 0);
        int p = end;
        int left = places;
        // two digits per division, from the right
        while (left >= 2) {
            long q = units / 100;
            int r = (int) (units - q * 100);
            buf[--p] = ONES[r];
            buf[--p] = TENS[r];
            units = q;
            left -= 2;
        }
        if (left == 1) {
            long q = units / 10;
            buf[--p] = (byte) ('0' + (units - q * 10));
            units = q;
        }
        if (places > 0) {
            buf[--p] = '.';
        }
        if (wholeDigits <= 0) {
            buf[--p] = '0';
        } else {
            while (units >= 100) {
                long q = units / 100;
                int r = (int) (units - q * 100);
                buf[--p] = ONES[r];
                buf[--p] = TENS[r];
                units = q;
            }
            if (units >= 10) {
                buf[--p] = ONES[(int) units];
                buf[--p] = TENS[(int) units];
            } else {
                buf[--p] = (byte) ('0' + units);
            }
        }
        return end;
    }
}
