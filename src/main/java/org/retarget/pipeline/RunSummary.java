package org.retarget.pipeline;

import com.fasterxml.jackson.annotation.JsonAutoDetect;
import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;

/**
 * The figures of one distance-based retargeting run (serialised, flat, as the {@code summary}
 * object of {@code --report}): the instance's size, the solver's work, the output's figures
 * against the transfer's, and the wall time of the frame loops.
 *
 * @param frames frames retargeted
 * @param stages K of {@code --steps}
 * @param instance the one-stage instance's size and weights
 * @param work what the solver did, over all frames and stages
 * @param figures the output's and the transfer's figures ({@link RunFigures})
 * @param solveSeconds wall time of the frame loops
 */
@JsonAutoDetect(fieldVisibility = JsonAutoDetect.Visibility.NONE, getterVisibility = JsonAutoDetect.Visibility.NONE,
        isGetterVisibility = JsonAutoDetect.Visibility.NONE)
@JsonPropertyOrder({"frames", "stages", "pairs", "anchors", "anchorWeight", "delta", "iterations", "evaluations",
    "meanIterations", "maxIterations", "meanEvaluations", "maxEvaluations", "residual", "transferResidual",
    "maxBoneLengthError", "sourceAcceleration", "accelerationRatio", "transferAccelerationRatio", "solveSeconds",
    "framesPerSecond"})
public record RunSummary(@JsonProperty("frames") int frames, @JsonProperty("stages") int stages, Instance instance,
        Work work, Figures figures, @JsonProperty("solveSeconds") double solveSeconds) {

    /**
     * @param pairs intra-frame pairs per frame (τ &gt; 0)
     * @param anchors inter-frame terms per frame from the second on (planted-feet terms not counted)
     * @param anchorWeight the weight of each inter-frame term ({@link DgpSettings#anchorWeight()} resolved)
     * @param delta Δ in file units
     */
    public record Instance(int pairs, int anchors, double anchorWeight, double delta) {
    }

    /**
     * @param iterations SPG iterations over all frames and stages
     * @param evaluations stress+gradient evaluations over all frames and stages
     * @param maxIterations on one frame (summed over stages)
     * @param maxEvaluations on one frame (summed over stages)
     */
    public record Work(long iterations, long evaluations, int maxIterations, int maxEvaluations) {
    }

    /**
     * @param residual pooled relative residual sqrt(Σ_t Σ π (d − δ)² / Σ_t Σ π δ²) of the output
     * @param transferResidual the same for angle transfer
     * @param maxBoneLengthError largest |‖x_v − x_p(v)‖ − ‖χ̂(v)‖| over frames and bones, file units,
     *     where χ̂(v) is the target's bone as the frame realises it (its OFFSET, or the position
     *     channels that replace it, as in the angle-transfer motion)
     * @param sourceAcceleration mean over frames and mapped vertices of ‖x^{t+1} − 2x^t + x^{t−1}‖ in
     *     the source, in target units per frame²
     * @param accelerationRatio mean vertex acceleration of the output over the source's
     * @param transferAccelerationRatio the same for angle transfer
     */
    public record Figures(double residual, double transferResidual, double maxBoneLengthError,
            double sourceAcceleration, double accelerationRatio, double transferAccelerationRatio) {
    }

    @JsonProperty
    public int pairs() {
        return instance.pairs();
    }

    @JsonProperty
    public int anchors() {
        return instance.anchors();
    }

    @JsonProperty
    public double anchorWeight() {
        return instance.anchorWeight();
    }

    @JsonProperty
    public double delta() {
        return instance.delta();
    }

    @JsonProperty
    public long iterations() {
        return work.iterations();
    }

    @JsonProperty
    public long evaluations() {
        return work.evaluations();
    }

    /** SPG iterations per frame (over stages). */
    @JsonProperty
    public double meanIterations() {
        return work.iterations() / (double) Math.max(1, frames);
    }

    @JsonProperty
    public int maxIterations() {
        return work.maxIterations();
    }

    /** Evaluations per frame (over stages). */
    @JsonProperty
    public double meanEvaluations() {
        return work.evaluations() / (double) Math.max(1, frames);
    }

    @JsonProperty
    public int maxEvaluations() {
        return work.maxEvaluations();
    }

    @JsonProperty
    public double residual() {
        return figures.residual();
    }

    @JsonProperty
    public double transferResidual() {
        return figures.transferResidual();
    }

    @JsonProperty
    public double maxBoneLengthError() {
        return figures.maxBoneLengthError();
    }

    @JsonProperty
    public double sourceAcceleration() {
        return figures.sourceAcceleration();
    }

    @JsonProperty
    public double accelerationRatio() {
        return figures.accelerationRatio();
    }

    @JsonProperty
    public double transferAccelerationRatio() {
        return figures.transferAccelerationRatio();
    }

    /** frames / solveSeconds. */
    @JsonProperty
    public double framesPerSecond() {
        return frames / Math.max(solveSeconds, 1e-12);
    }

    /** Microseconds per stress+gradient evaluation (wall time of the frame loops over evaluations). */
    public double microsecondsPerEvaluation() {
        return work.evaluations() == 0 ? 0 : solveSeconds * 1e6 / work.evaluations();
    }
}
