package org.retarget.analysis.plot;

import java.awt.Color;
import java.awt.Paint;
import java.io.Serializable;
import org.jfree.chart.renderer.PaintScale;

/**
 * A logarithmic colour scale for counts from 1 to {@code upper}: cool (dark blue) for a single
 * sample, through cyan, green and yellow, to warm (dark red) for the most frequent bin, after the
 * "turbo" colour map. Empty bins are not drawn, so they stay white.
 */
final class LogPaintScale implements PaintScale, Serializable {
    private static final long serialVersionUID = 1L;
    private static final double[] STOPS = {0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0};
    private static final int[][] COLOURS = {{48, 18, 59}, {65, 105, 225}, {30, 180, 230}, {50, 220, 140},
        {170, 235, 50}, {250, 190, 40}, {235, 90, 20}, {122, 4, 3}};

    private final double upper;

    LogPaintScale(double upper) {
        this.upper = Math.max(upper, 2);
    }

    @Override
    public double getLowerBound() {
        return 1;
    }

    @Override
    public double getUpperBound() {
        return upper;
    }

    @Override
    public Paint getPaint(double value) {
        double t = value <= 1 ? 0 : Math.min(1, Math.log(value) / Math.log(upper));
        return colour(t);
    }

    /** The colour at position {@code t} in [0, 1] of the map. */
    static Color colour(double t) {
        for (int k = 1; k < STOPS.length; k++) {
            if (t <= STOPS[k]) {
                double f = (t - STOPS[k - 1]) / (STOPS[k] - STOPS[k - 1]);
                int[] a = COLOURS[k - 1];
                int[] b = COLOURS[k];
                return new Color((int) Math.round(a[0] + f * (b[0] - a[0])), (int) Math.round(a[1] + f * (b[1] - a[1])),
                        (int) Math.round(a[2] + f * (b[2] - a[2])));
            }
        }
        int[] last = COLOURS[COLOURS.length - 1];
        return new Color(last[0], last[1], last[2]);
    }
}
