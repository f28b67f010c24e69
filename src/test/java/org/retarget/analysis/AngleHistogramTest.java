package org.retarget.analysis;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class AngleHistogramTest {
    private static int bin(double zetaDegrees, double omegaDegrees) {
        return AngleHistogram.binOf(2, Math.toRadians(zetaDegrees), Math.toRadians(omegaDegrees));
    }

    @Test
    void binsCoverTheClosedZetaRangeAndWrapOmega() {
        AngleHistogram h = AngleHistogram.ofBins(2, new int[] {bin(0, 0), bin(180, 359.999), bin(1.9, 361),
            bin(179.99, -1)}, 4);
        assertEquals(90, h.rows());
        assertEquals(180, h.columns());
        assertEquals(4, h.total());
        assertEquals(2, h.count(bin(0, 0)), "361° wraps to 1°, in the first bin with 0°");
        assertEquals(2, h.count(bin(178, 358)), "ζ = 180 falls in the last row; −1° wraps to 359°");
        assertEquals(2, h.nonEmpty());
        assertEquals(2.0 / 16200, h.coverage(), 1e-15);
        assertEquals(178.0, h.zetaFrom(bin(180, 359)));
        assertEquals(358.0, h.omegaFrom(bin(180, 359)));
    }

    @Test
    void totalVariationIsHalfTheL1DistanceOfTheNormalisedCounts() {
        AngleHistogram a = AngleHistogram.ofBins(10, new int[] {0, 0, 1, 2}, 4);
        AngleHistogram b = AngleHistogram.ofBins(10, new int[] {0, 3}, 2);
        // a: 0.5, 0.25, 0.25, 0; b: 0.5, 0, 0, 0.5 → ½ (0 + 0.25 + 0.25 + 0.5)
        assertEquals(0.5, a.totalVariation(b), 1e-15);
        assertEquals(0.0, a.totalVariation(a), 0);
        AngleHistogram empty = AngleHistogram.ofBins(10, new int[0], 0);
        assertEquals(1.0, a.totalVariation(empty));
        assertThrows(IllegalArgumentException.class, () -> a.totalVariation(AngleHistogram.ofBins(5, new int[0], 0)));
    }

    @Test
    void coarseningKeepsTheSamples() {
        int[] bins = {bin(0, 0), bin(3, 3), bin(9, 9), bin(11, 0), bin(179, 359)};
        AngleHistogram h = AngleHistogram.ofBins(2, bins, bins.length).coarsened(5);
        assertEquals(10.0, h.binDegrees());
        assertEquals(5, h.total());
        assertEquals(3, h.count(0));
        assertEquals(3, h.nonEmpty());
        assertThrows(IllegalArgumentException.class, () -> AngleHistogram.ofBins(2, bins, 5).coarsened(7));
    }

    @Test
    void rareBinsHoldAtMostTheRareMass() {
        // counts 1, 1, 2, 6, 90 (total 100)
        int[] b = {0, 1, 2, 3, 4};
        int[] c = {1, 1, 2, 6, 90};
        AngleHistogram h = AngleHistogram.ofCounts(10, b, c);
        assertEquals(0, h.rareThreshold(0.0));
        assertEquals(0, h.rareThreshold(0.019), "the level of 1s holds 2 %: more than 1.9 %");
        assertEquals(1, h.rareThreshold(0.02));
        assertEquals(2, h.rareThreshold(0.05));
        assertEquals(6, h.rareThreshold(0.10));
        assertTrue(h.rareThreshold(0.5) < 90);
    }

    @Test
    void binSizesMustDivide180() {
        assertThrows(IllegalArgumentException.class, () -> AngleHistogram.rowsFor(7));
        assertThrows(IllegalArgumentException.class, () -> AngleHistogram.rowsFor(0));
        assertEquals(36, AngleHistogram.rowsFor(5));
    }
}
