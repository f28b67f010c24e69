package org.retarget.analysis;

import org.retarget.represent.AncestorRule;

/**
 * How {@link DatabaseSampler} draws its samples.
 *
 * @param fraction   probability with which each frame of each file is drawn, in (0, 1]
 * @param repeats    independent samples drawn (the first is the database's histogram; the others
 *                   measure stability)
 * @param seed       the seed; with the same seed and files the samples are the same
 * @param binDegrees bin size of the histograms, dividing 180
 * @param rule       the ancestor rule of the angles
 * @param grouping   how joints of different skeletons pool
 */
public record SamplingOptions(double fraction, int repeats, long seed, double binDegrees, AncestorRule rule,
        JointGrouping grouping) {

    /** Options grouping joints by name. */
    public SamplingOptions(double fraction, int repeats, long seed, double binDegrees, AncestorRule rule) {
        this(fraction, repeats, seed, binDegrees, rule, JointGrouping.NAME);
    }

    /** Checks the ranges. */
    public SamplingOptions {
        if (!(fraction > 0 && fraction <= 1)) {
            throw new IllegalArgumentException("the sampling probability must be in (0, 1], was " + fraction);
        }
        if (repeats < 1) {
            throw new IllegalArgumentException("the number of samples must be >= 1, was " + repeats);
        }
        AngleHistogram.rowsFor(binDegrees);
    }
}
