package org.retarget.analysis.plot;

import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * A motion's channel values packed losslessly for the viewer page, column after column (channel
 * after channel, each over all frames). A channel whose every value is a decimal with {@code d}
 * places (as BVH files write them: degrees for rotations) is stored as the integers
 * {@code k_t = value_t · 10^d}, second differences {@code k_t − 2k_{t−1} + k_{t−2}} (with
 * {@code k_{−1} = k_{−2} = 0}) as zig-zag LEB128 varints: a smooth channel takes one or two bytes a
 * frame. It decodes as {@code k / 10^d} (times {@code π/180} for a rotation), which IEEE arithmetic
 * rounds to exactly the double the reader parsed; every channel is checked to decode to its values
 * exactly (bit for bit, except that a −0 comes back as 0), and one that does not (computed values of
 * 17 digits) is stored as raw little-endian float64 instead, {@code d = −1}. So the page computes its positions from the very numbers the
 * project's forward kinematics uses.
 */
public final class PackedChannels {
    /** The most decimal places tried. */
    static final int MAX_DECIMALS = 15;
    /** Integers stay below this magnitude so that second differences and their zig-zag code are exact doubles. */
    private static final double MAX_INTEGER = 0x1p49;
    /** {@code π/180} as the page computes it ({@code Math.PI / 180} in JavaScript). */
    static final double DEGREE = Math.PI / 180;
    private static final double[] POWERS_OF_TEN = new double[MAX_DECIMALS + 1];

    static {
        double p = 1;
        for (int i = 0; i <= MAX_DECIMALS; i++) {
            POWERS_OF_TEN[i] = p;
            p *= 10;
        }
    }

    private final int[] decimals;
    private final byte[] bytes;

    private PackedChannels(int[] decimals, byte[] bytes) {
        this.decimals = decimals;
        this.bytes = bytes;
    }

    /** Packs every channel of {@code motion}. */
    public static PackedChannels of(Motion motion) {
        Skeleton s = motion.skeleton();
        boolean[] rotation = rotationColumns(s);
        int frames = motion.frameCount();
        int[] decimals = new int[s.channelCount()];
        ByteArrayOutputStream out = new ByteArrayOutputStream(Math.max(32, 2 * frames * s.channelCount()));
        for (int c = 0; c < decimals.length; c++) {
            int d = decimals(motion, c, rotation[c]);
            decimals[c] = d;
            if (d < 0) {
                ByteBuffer raw = ByteBuffer.allocate(8 * frames).order(ByteOrder.LITTLE_ENDIAN);
                for (int t = 0; t < frames; t++) {
                    raw.putDouble(motion.value(t, c));
                }
                out.writeBytes(raw.array());
                continue;
            }
            double scale = POWERS_OF_TEN[d];
            long k1 = 0;
            long k2 = 0;
            for (int t = 0; t < frames; t++) {
                long k = (long) Math.rint(sourceNumber(motion.value(t, c), rotation[c]) * scale);
                writeVarint(out, k - 2 * k1 + k2);
                k2 = k1;
                k1 = k;
            }
        }
        return new PackedChannels(decimals, out.toByteArray());
    }

    /** Per channel the decimal places of its integers, or −1 for raw float64. */
    public int[] decimals() {
        return decimals.clone();
    }

    /** The packed bytes, channel after channel. */
    public byte[] bytes() {
        return bytes.clone();
    }

    /** Number of packed bytes. */
    public int size() {
        return bytes.length;
    }

    /**
     * The values packed in {@code bytes}, row after row as in {@link Motion} (the page's decoding,
     * done in Java: for tests and as the format's reference).
     */
    public static double[] decode(byte[] bytes, int frames, int[] decimals, boolean[] rotation) {
        int channels = decimals.length;
        double[] values = new double[frames * channels];
        ByteBuffer in = ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN);
        for (int c = 0; c < channels; c++) {
            int d = decimals[c];
            if (d < 0) {
                for (int t = 0; t < frames; t++) {
                    values[t * channels + c] = in.getDouble();
                }
                continue;
            }
            double scale = POWERS_OF_TEN[d];
            double k1 = 0;
            double k2 = 0;
            for (int t = 0; t < frames; t++) {
                double k = readVarint(in) + 2 * k1 - k2;
                values[t * channels + c] = rotation[c] ? (k / scale) * DEGREE : k / scale;
                k2 = k1;
                k1 = k;
            }
        }
        if (in.hasRemaining()) {
            throw new IllegalArgumentException(in.remaining() + " bytes left over after " + channels + " channels");
        }
        return values;
    }

    /** Per column of {@code s}: whether it is a rotation channel. */
    public static boolean[] rotationColumns(Skeleton s) {
        boolean[] rotation = new boolean[s.channelCount()];
        for (int v = 0; v < s.vertexCount(); v++) {
            for (int k = 0; k < s.channelCount(v); k++) {
                rotation[s.channelStart(v) + k] = s.channel(v, k).isRotation();
            }
        }
        return rotation;
    }

    /** The fewest decimal places with which every value of column {@code c} decodes exactly, or −1. */
    private static int decimals(Motion motion, int c, boolean rotation) {
        for (int d = 0; d <= MAX_DECIMALS; d++) {
            if (decodesExactly(motion, c, rotation, d)) {
                return d;
            }
        }
        return -1;
    }

    private static boolean decodesExactly(Motion motion, int c, boolean rotation, int d) {
        double scale = POWERS_OF_TEN[d];
        for (int t = 0; t < motion.frameCount(); t++) {
            double v = motion.value(t, c);
            double rounded = Math.rint(sourceNumber(v, rotation) * scale);
            if (!(Math.abs(rounded) < MAX_INTEGER)) {
                return false;
            }
            double k = (long) rounded;
            if ((rotation ? (k / scale) * DEGREE : k / scale) != v) {
                return false;
            }
        }
        return true;
    }

    /** The number as the file wrote it: degrees for a rotation. */
    private static double sourceNumber(double value, boolean rotation) {
        return rotation ? Math.toDegrees(value) : value;
    }

    private static void writeVarint(ByteArrayOutputStream out, long v) {
        long z = (v << 1) ^ (v >> 63);
        while ((z & ~0x7FL) != 0) {
            out.write((int) ((z & 0x7F) | 0x80));
            z >>>= 7;
        }
        out.write((int) z);
    }

    /** A zig-zag varint as the page reads it: in doubles, exact below 2^53. */
    private static double readVarint(ByteBuffer in) {
        double z = 0;
        double weight = 1;
        int b;
        do {
            b = in.get() & 0xFF;
            z += (b & 0x7F) * weight;
            weight *= 128;
        } while ((b & 0x80) != 0);
        return z % 2 == 0 ? z / 2 : -(z + 1) / 2;
    }

}
