package org.retarget.pipeline;

/**
 * Where the solve of each frame starts, θ0 over the variables of {@link FrameSolver#columns()}: at a
 * restart the guide's angles; else {@link WarmStart}'s prediction from the previous solution θ̂_{t−1},
 * the guide's change of angles θ_t − θ_{t−1} (each wrapped into (−π, π]; on one tree the source's
 * own) and, for {@link WarmStart#EXTRAPOLATED} from the third frame after a restart on, the bounded
 * share m·(c_{t−1} − c_{t−2}) of the last change of the correction c = θ̂ − θ (at most
 * {@link WarmStart#MAX_TREND} per angle). Carries the previous solution and corrections from frame
 * to frame.
 */
final class WarmStartPredictor {
    private final WarmStart mode;
    private final int[] columns;
    private final double momentum;
    private final double[] previousTheta;
    private final double[] correction;
    private final double[] previousCorrection;
    private int sinceRestart;

    WarmStartPredictor(WarmStart mode, int[] columns) {
        this.mode = mode;
        this.columns = columns;
        this.momentum = mode.correctionMomentum();
        this.previousTheta = new double[columns.length];
        this.correction = new double[columns.length];
        this.previousCorrection = new double[columns.length];
    }

    /** θ0 of a restart: the guide's angles ({@code guideRow}: a channel row). */
    void restart(double[] guideRow, double[] theta0) {
        for (int j = 0; j < columns.length; j++) {
            theta0[j] = guideRow[columns[j]];
        }
    }

    /** θ0 after a solved frame, from the guide's rows of this frame and the previous one. */
    void predict(double[] guideRow, double[] previousGuideRow, double[] theta0) {
        boolean follow = mode != WarmStart.PLAIN;
        for (int j = 0; j < columns.length; j++) {
            double change = follow ? Angles.wrap(guideRow[columns[j]] - previousGuideRow[columns[j]]) : 0;
            theta0[j] = previousTheta[j] + change;
            if (sinceRestart >= 2) {
                double trend = momentum * (correction[j] - previousCorrection[j]);
                theta0[j] += Math.max(-WarmStart.MAX_TREND, Math.min(WarmStart.MAX_TREND, trend));
            }
        }
    }

    /** Records the solution {@code theta} of a frame whose guide row is {@code guideRow}. */
    void solved(double[] theta, double[] guideRow, boolean restart) {
        for (int j = 0; j < columns.length; j++) {
            previousTheta[j] = theta[j];
            previousCorrection[j] = correction[j];
            correction[j] = theta[j] - guideRow[columns[j]];
        }
        sinceRestart = restart ? 1 : sinceRestart + 1;
    }

    /** The last solution, one angle per variable (owned: do not modify). */
    double[] previous() {
        return previousTheta;
    }
}
