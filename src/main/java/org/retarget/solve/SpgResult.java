package org.retarget.solve;

/**
 * The outcome of one {@link SpgSolver#minimize} call.
 *
 * @param x the best feasible point seen (lowest value among all evaluated points); a new array
 *     owned by the caller
 * @param value the objective at {@code x}
 * @param iterations accepted SPG steps
 * @param evaluations calls of {@link Objective#valueAndGradient}, the one at {@code x0} included
 * @param stopReason why the solver stopped
 * @param lastSpectralStep the spectral step λ the next iteration would have used; pass it as
 *     {@code initialSpectralStep} to a following, similar solve to carry it over
 */
public record SpgResult(double[] x, double value, int iterations, int evaluations, StopReason stopReason,
        double lastSpectralStep) {
}
