package org.retarget.analysis;

import java.util.List;

/**
 * The (ζ, ω) statistics of one joint (or group of like-named joints) over a motion database.
 *
 * @param name        the group's name (a joint or End Site name)
 * @param angleVertex the vertex at which ζ is measured (ancestor a1) on most skeletons that
 *                    contributed, e.g. LeftLeg (the knee) for LeftFoot on CMU
 * @param files       how many files contributed
 * @param histograms  one per repeat, the first being the database's histogram
 */
public record JointStatistics(String name, String angleVertex, int files, List<AngleHistogram> histograms) {
    public JointStatistics {
        histograms = List.copyOf(histograms);
        if (histograms.isEmpty()) {
            throw new IllegalArgumentException("a joint needs at least one histogram");
        }
    }

    /** The histogram of the first repeat. */
    public AngleHistogram histogram() {
        return histograms.get(0);
    }

    /** The sample size of the first repeat. */
    public long samples() {
        return histogram().total();
    }

    /** Mean total-variation distance over all pairs of repeats, NaN with one repeat. */
    public double meanTotalVariation(int coarsen) {
        double sum = 0;
        int pairs = 0;
        for (int i = 0; i < histograms.size(); i++) {
            for (int j = i + 1; j < histograms.size(); j++) {
                sum += coarse(i, coarsen).totalVariation(coarse(j, coarsen));
                pairs++;
            }
        }
        return pairs == 0 ? Double.NaN : sum / pairs;
    }

    /** Largest total-variation distance over all pairs of repeats, NaN with one repeat. */
    public double maxTotalVariation(int coarsen) {
        double max = Double.NaN;
        for (int i = 0; i < histograms.size(); i++) {
            for (int j = i + 1; j < histograms.size(); j++) {
                double tv = coarse(i, coarsen).totalVariation(coarse(j, coarsen));
                max = Double.isNaN(max) ? tv : Math.max(max, tv);
            }
        }
        return max;
    }

    private AngleHistogram coarse(int i, int factor) {
        return factor == 1 ? histograms.get(i) : histograms.get(i).coarsened(factor);
    }
}
