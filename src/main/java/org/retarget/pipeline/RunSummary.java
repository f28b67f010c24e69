package org.retarget.pipeline;

/**
 * The figures of one distance-based retargeting run (serialised as the {@code summary} object of
 * {@code --report}).
 *
 * @param frames frames retargeted
 * @param stages K of {@code --steps}
 * @param pairs intra-frame pairs per frame (τ > 0)
 * @param anchors inter-frame terms per frame from the second on (planted-feet terms not counted)
 * @param anchorWeight the weight of each inter-frame term ({@link DgpSettings#anchorWeight()} resolved)
 * @param delta Δ in file units
 * @param iterations SPG iterations over all frames and stages
 * @param evaluations stress+gradient evaluations over all frames and stages
 * @param meanIterations per frame
 * @param maxIterations on one frame (summed over stages)
 * @param meanEvaluations per frame
 * @param maxEvaluations on one frame (summed over stages)
 * @param residual pooled relative residual sqrt(Σ_t Σ π (d − δ)² / Σ_t Σ π δ²) of the output
 * @param transferResidual the same for angle transfer
 * @param maxBoneLengthError largest |‖x_v − x_p(v)‖ − ‖χ̂(v)‖| over frames and bones, file units,
 *     where χ̂(v) is the target's bone as the frame realises it (its OFFSET, or the position channels
 *     that replace it, as in the angle-transfer motion)
 * @param sourceAcceleration mean over frames and vertices (joints and End Sites) of
 *     ‖x^{t+1} − 2x^t + x^{t−1}‖ in the source, file units per frame²
 * @param accelerationRatio mean vertex acceleration of the output over the source's
 * @param transferAccelerationRatio the same for angle transfer
 * @param solveSeconds wall time of the frame loops
 * @param framesPerSecond frames / solveSeconds
 */
public record RunSummary(int frames, int stages, int pairs, int anchors, double anchorWeight, double delta,
        long iterations, long evaluations, double meanIterations, int maxIterations, double meanEvaluations, int maxEvaluations,
        double residual, double transferResidual, double maxBoneLengthError, double sourceAcceleration,
        double accelerationRatio,
        double transferAccelerationRatio, double solveSeconds, double framesPerSecond) {

    /** Microseconds per stress+gradient evaluation (wall time of the frame loops over evaluations). */
    public double microsecondsPerEvaluation() {
        return evaluations == 0 ? 0 : solveSeconds * 1e6 / evaluations;
    }
}
