package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class WarmStartPredictorTest {
    /** Two variables on channel columns 1 and 3 of a four-channel row. */
    private static final int[] COLUMNS = {1, 3};

    private static double[] row(double a, double b) {
        return new double[] {99, a, -99, b};
    }

    @Test
    void aRestartStartsFromTheGuidesAngles() {
        WarmStartPredictor p = new WarmStartPredictor(WarmStart.EXTRAPOLATED, COLUMNS);
        double[] theta0 = new double[2];
        p.restart(row(0.25, -1.5), theta0);
        assertArrayEquals(new double[] {0.25, -1.5}, theta0);
    }

    @Test
    void plainStartsFromThePreviousSolutionWhateverTheGuideDoes() {
        WarmStartPredictor p = new WarmStartPredictor(WarmStart.PLAIN, COLUMNS);
        p.solved(new double[] {0.3, 0.4}, row(0.1, 0.2), true);
        double[] theta0 = new double[2];
        p.predict(row(1.1, -0.8), row(0.1, 0.2), theta0);
        assertArrayEquals(new double[] {0.3, 0.4}, theta0);
    }

    @Test
    void predictedMovesThePreviousSolutionByTheGuidesWrappedChange() {
        WarmStartPredictor p = new WarmStartPredictor(WarmStart.PREDICTED, COLUMNS);
        p.solved(new double[] {0.3, 3.0}, row(0.1, 3.1), true);
        double[] theta0 = new double[2];
        // the second angle crosses ±π: its change is +0.0832, not −6.2
        p.predict(row(0.15, -3.1), row(0.1, 3.1), theta0);
        assertEquals(0.35, theta0[0], 1e-15);
        assertEquals(3.0 + (2 * Math.PI - 6.2), theta0[1], 1e-12);
        // the correction θ̂ − θ stays what it was, however long the run
        for (int t = 0; t < 5; t++) {
            p.solved(new double[] {0.3 + 0.1 * t, 3.0}, row(0.1 + 0.1 * t, 3.1), false);
        }
        p.predict(row(0.6, 3.1), row(0.5, 3.1), theta0);
        assertEquals(0.8, theta0[0], 1e-12);
    }

    @Test
    void extrapolatedAddsHalfTheCorrectionsLastChangeBoundedAndOnlyAfterTwoSolvedFrames() {
        WarmStartPredictor p = new WarmStartPredictor(WarmStart.EXTRAPOLATED, COLUMNS);
        double[] guide = row(0, 0);
        double[] theta0 = new double[2];
        p.solved(new double[] {0.010, 0.5}, guide, true);
        p.predict(guide, guide, theta0);
        // one frame since the restart: no trend yet
        assertArrayEquals(new double[] {0.010, 0.5}, theta0, 1e-15);
        p.solved(new double[] {0.016, 1.5}, guide, false);
        p.predict(guide, guide, theta0);
        // corrections changed by 0.006 (half: 0.003) and by 1.0 (half 0.5, bounded at MAX_TREND)
        assertEquals(0.016 + 0.003, theta0[0], 1e-15);
        assertEquals(1.5 + WarmStart.MAX_TREND, theta0[1], 1e-15);
        // a restart starts the count again
        p.solved(new double[] {0.5, 0.5}, guide, true);
        p.predict(guide, guide, theta0);
        assertArrayEquals(new double[] {0.5, 0.5}, theta0, 1e-15);
    }
}
