package org.retarget.analysis;

import java.util.Arrays;

/**
 * An immutable 2D histogram of (ζ, ω) pairs on square bins of {@code binDegrees}: ζ ∈ [0, 180] in
 * {@code 180 / binDegrees} rows (ζ = 180 falls in the last), ω ∈ [0, 360) in {@code 360 / binDegrees}
 * columns. Stored sparse: the indices of the non-empty bins ({@code row × columns + column},
 * ascending) and their counts, so that thousands of joints fit in memory.
 */
public final class AngleHistogram {
    private final double binDegrees;
    private final int rows;
    private final int columns;
    private final int[] bins;
    private final int[] counts;
    private final long total;

    private AngleHistogram(double binDegrees, int[] bins, int[] counts) {
        this.binDegrees = binDegrees;
        this.rows = rowsFor(binDegrees);
        this.columns = 2 * rows;
        this.bins = bins;
        this.counts = counts;
        long t = 0;
        for (int c : counts) {
            t += c;
        }
        this.total = t;
    }

    /** The number of ζ rows for a bin size; throws unless the size divides 180°. */
    public static int rowsFor(double binDegrees) {
        double r = 180 / binDegrees;
        long rounded = Math.round(r);
        if (!(binDegrees > 0) || Math.abs(r - rounded) > 1e-9 || rounded < 1 || rounded > 18_000) {
            throw new IllegalArgumentException("the bin size must divide 180 degrees (e.g. 1, 2, 5, 10), was " + binDegrees);
        }
        return (int) rounded;
    }

    /** The bin index of an angle pair in radians (ζ clamped to [0, π], ω wrapped to [0, 2π)). */
    public static int binOf(double binDegrees, double zetaRadians, double omegaRadians) {
        int rows = rowsFor(binDegrees);
        return binOf(rows, binDegrees, zetaRadians, omegaRadians);
    }

    static int binOf(int rows, double binDegrees, double zetaRadians, double omegaRadians) {
        double z = Math.toDegrees(zetaRadians);
        double w = Math.toDegrees(omegaRadians);
        w = w - 360 * Math.floor(w / 360);
        int r = (int) Math.floor(z / binDegrees);
        int c = (int) Math.floor(w / binDegrees);
        r = Math.max(0, Math.min(rows - 1, r));
        c = Math.max(0, Math.min(2 * rows - 1, c));
        return r * 2 * rows + c;
    }

    /** A histogram of the given bin indices (any order, repeats counted); the array is not kept. */
    public static AngleHistogram ofBins(double binDegrees, int[] binIndices, int length) {
        int rows = rowsFor(binDegrees);
        int[] sorted = Arrays.copyOf(binIndices, length);
        Arrays.sort(sorted);
        int distinct = 0;
        for (int i = 0; i < length; i++) {
            if (sorted[i] < 0 || sorted[i] >= 2 * rows * rows) {
                throw new IllegalArgumentException("bin index " + sorted[i] + " out of range");
            }
            if (i == 0 || sorted[i] != sorted[i - 1]) {
                distinct++;
            }
        }
        int[] b = new int[distinct];
        int[] c = new int[distinct];
        int k = -1;
        for (int i = 0; i < length; i++) {
            if (i == 0 || sorted[i] != sorted[i - 1]) {
                b[++k] = sorted[i];
            }
            c[k]++;
        }
        return new AngleHistogram(binDegrees, b, c);
    }

    /** A histogram from non-empty bins and their counts (copied; bins need not be sorted). */
    public static AngleHistogram ofCounts(double binDegrees, int[] binIndices, int[] binCounts) {
        int rows = rowsFor(binDegrees);
        Integer[] order = new Integer[binIndices.length];
        for (int i = 0; i < order.length; i++) {
            order[i] = i;
        }
        Arrays.sort(order, (x, y) -> Integer.compare(binIndices[x], binIndices[y]));
        int[] b = new int[order.length];
        int[] c = new int[order.length];
        for (int i = 0; i < order.length; i++) {
            b[i] = binIndices[order[i]];
            c[i] = binCounts[order[i]];
            if (b[i] < 0 || b[i] >= 2 * rows * rows || c[i] <= 0 || (i > 0 && b[i] == b[i - 1])) {
                throw new IllegalArgumentException("bad bin " + b[i] + " with count " + c[i]);
            }
        }
        return new AngleHistogram(binDegrees, b, c);
    }

    public double binDegrees() {
        return binDegrees;
    }

    /** Number of ζ rows. */
    public int rows() {
        return rows;
    }

    /** Number of ω columns. */
    public int columns() {
        return columns;
    }

    /** All bins, {@code rows × columns}. */
    public int binCount() {
        return rows * columns;
    }

    /** Number of samples. */
    public long total() {
        return total;
    }

    /** Number of non-empty bins. */
    public int nonEmpty() {
        return bins.length;
    }

    /** Fraction of the bins that hold at least one sample, in [0, 1]. */
    public double coverage() {
        return (double) bins.length / binCount();
    }

    /** The k-th non-empty bin (ascending index). */
    public int bin(int k) {
        return bins[k];
    }

    /** The count of the k-th non-empty bin. */
    public int countAt(int k) {
        return counts[k];
    }

    /** The count in bin {@code index}. */
    public int count(int index) {
        int k = Arrays.binarySearch(bins, index);
        return k >= 0 ? counts[k] : 0;
    }

    /** The largest count of a bin. */
    public int maxCount() {
        int m = 0;
        for (int c : counts) {
            m = Math.max(m, c);
        }
        return m;
    }

    /** Lower ζ edge of bin {@code index}, degrees. */
    public double zetaFrom(int index) {
        return (index / columns) * binDegrees;
    }

    /** Lower ω edge of bin {@code index}, degrees. */
    public double omegaFrom(int index) {
        return (index % columns) * binDegrees;
    }

    /**
     * Total-variation distance ½ Σ |p − q| between the normalised histograms, in [0, 1]; 0 for two
     * empty histograms, 1 if exactly one is empty.
     */
    public double totalVariation(AngleHistogram other) {
        requireSameBins(other);
        if (total == 0 || other.total == 0) {
            return total == other.total ? 0 : 1;
        }
        double sum = 0;
        int i = 0;
        int j = 0;
        while (i < bins.length || j < other.bins.length) {
            int bi = i < bins.length ? bins[i] : Integer.MAX_VALUE;
            int bj = j < other.bins.length ? other.bins[j] : Integer.MAX_VALUE;
            double p = 0;
            double q = 0;
            if (bi <= bj) {
                p = (double) counts[i++] / total;
            }
            if (bj <= bi) {
                q = (double) other.counts[j++] / other.total;
            }
            sum += Math.abs(p - q);
        }
        return 0.5 * sum;
    }

    /** The same samples on bins {@code factor} times larger (factor must divide the rows). */
    public AngleHistogram coarsened(int factor) {
        if (factor < 1 || rows % factor != 0) {
            throw new IllegalArgumentException("cannot coarsen " + rows + " rows by " + factor);
        }
        int[] idx = new int[bins.length];
        int newColumns = columns / factor;
        for (int k = 0; k < bins.length; k++) {
            int r = bins[k] / columns / factor;
            int c = (bins[k] % columns) / factor;
            idx[k] = r * newColumns + c;
        }
        // merge equal indices
        double size = binDegrees * factor;
        int[] uniqueBins = java.util.stream.IntStream.of(idx).distinct().sorted().toArray();
        int[] sums = new int[uniqueBins.length];
        for (int k = 0; k < idx.length; k++) {
            sums[Arrays.binarySearch(uniqueBins, idx[k])] += counts[k];
        }
        return new AngleHistogram(size, uniqueBins, sums);
    }

    /**
     * The count at or below which a non-empty bin is "rare": the bins holding the least samples,
     * taken whole count level by count level, whose total stays within {@code massFraction} of all
     * samples. 0 when even the emptiest level holds more (then only empty bins are rare).
     */
    public int rareThreshold(double massFraction) {
        if (!(massFraction >= 0 && massFraction < 1)) {
            throw new IllegalArgumentException("the rare mass must be in [0, 1), was " + massFraction);
        }
        int[] sorted = counts.clone();
        Arrays.sort(sorted);
        double budget = massFraction * total;
        long cumulative = 0;
        int threshold = 0;
        int i = 0;
        while (i < sorted.length) {
            int level = sorted[i];
            long levelMass = 0;
            while (i < sorted.length && sorted[i] == level) {
                levelMass += level;
                i++;
            }
            if (cumulative + levelMass > budget) {
                break;
            }
            cumulative += levelMass;
            threshold = level;
        }
        return threshold;
    }

    private void requireSameBins(AngleHistogram other) {
        if (other.rows != rows) {
            throw new IllegalArgumentException("histograms of " + binDegrees + "° and " + other.binDegrees
                    + "° bins cannot be compared");
        }
    }
}
