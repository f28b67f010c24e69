package org.retarget.bvh;

import java.util.Arrays;

/**
 * The motion values a file wrote with an exponent ({@code 1.5e-20}, {@code -1.23785e-05}): their
 * positions in the motion's values (frame × channel count + column, ascending) and their texts, so
 * that {@link BvhWriter#keeping} writes the unchanged ones back as they were.
 */
public final class ExponentValues {
    /** No value written with an exponent. */
    public static final ExponentValues NONE = new ExponentValues(new int[0], new int[] {0}, new byte[0]);
    /** Longer texts are not kept (the value is then written on the writer's grid). */
    static final int MAX_TEXT = 64;

    private final int[] positions;
    private final int[] starts;
    private final byte[] text;

    private ExponentValues(int[] positions, int[] starts, byte[] text) {
        this.positions = positions;
        this.starts = starts;
        this.text = text;
    }

    /** How many values were written with an exponent (and a text of at most {@value #MAX_TEXT} bytes). */
    public int count() {
        return positions.length;
    }

    /** The position of the {@code k}-th value in the motion's values. */
    int position(int k) {
        return positions[k];
    }

    /** The index {@code k} of the value at {@code position} in the motion's values; −1 if it has none. */
    int indexOf(int position) {
        int k = Arrays.binarySearch(positions, position);
        return k >= 0 ? k : -1;
    }

    /** The text of the {@code k}-th value, as the file wrote it. */
    public String text(int k) {
        return new String(text, starts[k], starts[k + 1] - starts[k], java.nio.charset.StandardCharsets.ISO_8859_1);
    }

    /** Puts the text of the {@code k}-th value at {@code buf[at]}; returns the new end. */
    int putText(int k, byte[] buf, int at) {
        int length = starts[k + 1] - starts[k];
        System.arraycopy(text, starts[k], buf, at, length);
        return at + length;
    }

    /** Collects the values in ascending position. */
    static final class Builder {
        private int[] positions = new int[0];
        private int[] starts = {0};
        private byte[] text = new byte[0];
        private int count;

        /** Adds the value at {@code position} written as {@code s[from, to)}; longer texts are skipped. */
        void add(int position, byte[] s, int from, int to) {
            int length = to - from;
            if (length > MAX_TEXT) {
                return;
            }
            if (count == positions.length) {
                positions = Arrays.copyOf(positions, Math.max(8, 2 * count));
                starts = Arrays.copyOf(starts, positions.length + 1);
            }
            int at = starts[count];
            if (at + length > text.length) {
                text = Arrays.copyOf(text, Math.max(at + length, 2 * text.length));
            }
            System.arraycopy(s, from, text, at, length);
            positions[count] = position;
            starts[++count] = at + length;
        }

        ExponentValues build() {
            return count == 0 ? NONE : new ExponentValues(Arrays.copyOf(positions, count),
                    Arrays.copyOf(starts, count + 1), Arrays.copyOf(text, starts[count]));
        }
    }
}
