package org.retarget.bvh;

import java.util.Arrays;
import org.retarget.skeleton.Skeleton;

/**
 * The values a file wrote in the position channels of the joints read as added to their OFFSET
 * ({@link Skeleton#positionsAddedToOffset}): the model holds their translations {@code o + p}, from
 * which {@code (o + p) − o} does not always give {@code p} back bit for bit (and {@code o + (−0)} is
 * {@code o}), so that {@link BvhWriter#keeping} writes these where translation and OFFSET are unchanged.
 */
public final class AddedPositions {
    /** No joint read as added. */
    public static final AddedPositions NONE = new AddedPositions(new int[0], 0, new double[0]);

    /** Per motion column, its index among the kept columns, or −1; empty for {@link #NONE}. */
    private final int[] slot;
    private final int count;
    /** {@code values[frame · count + slot]}. */
    private final double[] values;

    private AddedPositions(int[] slot, int count, double[] values) {
        this.slot = slot;
        this.count = count;
        this.values = values;
    }

    /**
     * The file's values {@code values} ({@code frames} rows of {@code s}'s channels, as read) of the
     * position channels of the vertices {@code added} marks.
     */
    static AddedPositions of(Skeleton s, boolean[] added, double[] values, int frames) {
        int width = s.channelCount();
        int[] slot = new int[width];
        Arrays.fill(slot, -1);
        int count = 0;
        for (int v = 0; v < s.vertexCount(); v++) {
            for (int k = 0; added[v] && k < s.channelCount(v); k++) {
                if (!s.channel(v, k).isRotation()) {
                    slot[s.channelStart(v) + k] = count++;
                }
            }
        }
        if (count == 0) {
            return NONE;
        }
        double[] kept = new double[frames * count];
        for (int c = 0; c < width; c++) {
            if (slot[c] >= 0) {
                for (int t = 0; t < frames; t++) {
                    kept[t * count + slot[c]] = values[t * width + c];
                }
            }
        }
        return new AddedPositions(slot, count, kept);
    }

    /** Whether motion column {@code column} is a position channel of a joint read as added. */
    boolean has(int column) {
        return column < slot.length && slot[column] >= 0;
    }

    /** The file's value at {@code frame}, {@code column} (one that {@link #has}). */
    double value(int frame, int column) {
        return values[frame * count + slot[column]];
    }
}
