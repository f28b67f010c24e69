package org.retarget.pipeline;

import org.retarget.dgp.InterFrame;
import org.retarget.solve.SpgOptions;

/**
 * Settings of {@link DistanceRetargeting}.
 *
 * @param deltaHeightFraction the interaction threshold Δ as a fraction of the source skeleton's
 *     height (used when {@code deltaUnits} is NaN)
 * @param deltaUnits Δ in file units, or NaN for {@code deltaHeightFraction × height}
 * @param interactionHorizonFrames how far ahead the interaction distance looks, in frames
 *     ({@code Double.POSITIVE_INFINITY}: unbounded)
 * @param interFrame the form of the inter-frame terms
 * @param warmStart where frame t ≥ 2 starts
 * @param carrySpectralStep whether the spectral step λ of frame t − 1 starts frame t (otherwise λ0
 *     of SPG2 every frame)
 * @param transferCheck whether frame t ≥ 2 starts from the transfer angles when their stress is
 *     lower than the warm start's (see {@link DistanceRetargeting})
 * @param steps K ≥ 1 chained stages with linearly interpolated bone lengths
 * @param spg the solver settings (tolerances, limits, non-monotone rule)
 * @param anchorWeight the weight of every inter-frame term (the paper: 1), or NaN for the balanced
 *     weight Σ π_path / anchors ({@link org.retarget.dgp.DynDgp#balancedAnchorWeight})
 * @param footWeight weight of the anchors that hold planted feet where the angle transfer puts
 *     them ({@link PlantedFeet}; not in the paper); 0: off, the paper's instance
 */
public record DgpSettings(double deltaHeightFraction, double deltaUnits, double interactionHorizonFrames,
        InterFrame interFrame, WarmStart warmStart, boolean carrySpectralStep, boolean transferCheck, int steps,
        SpgOptions spg, double anchorWeight, double footWeight) {

    /**
     * Default relative-decrease tolerance over the last M = 10 iterations, the knee of the measured
     * curve (ToleranceCurveBenchmark, clavicles × 0.7): on cmu/01_03, 05_20 and 13_26 the residual is
     * within 1.5 % of the 1e-4 figure and the acceleration ratio ≤ 1.07, at 24–33 evaluations per
     * frame (1e-3: 35–47 evaluations, ≤ 1.05; 1e-2: 18–22, ≤ 1.11; 1e-4: 81–93, ≤ 1.03).
     */
    public static final double DEFAULT_RELATIVE_TOLERANCE = 3e-3;
    /** Default weight of the planted-feet anchors (0 would be off). */
    public static final double DEFAULT_FOOT_WEIGHT = 1.0;
    /** Default projected-gradient tolerance ε (rarely the binding stop: the stress is flat). */
    public static final double DEFAULT_GRADIENT_TOLERANCE = 1e-8;
    /** Default iteration limit per frame and stage. */
    public static final int DEFAULT_MAX_ITERATIONS = 200;
    /** Default evaluation limit per frame and stage. */
    public static final int DEFAULT_MAX_EVALUATIONS = 400;

    public DgpSettings {
        if (steps < 1) {
            throw new IllegalArgumentException("--steps must be >= 1, was " + steps);
        }
        if (Double.isNaN(deltaUnits) && !(deltaHeightFraction >= 0)) {
            throw new IllegalArgumentException("delta fraction must be >= 0, was " + deltaHeightFraction);
        }
        if (!Double.isNaN(deltaUnits) && !(deltaUnits >= 0)) {
            throw new IllegalArgumentException("--delta must be >= 0, was " + deltaUnits);
        }
        if (!Double.isNaN(anchorWeight) && (!(anchorWeight > 0) || Double.isInfinite(anchorWeight))) {
            throw new IllegalArgumentException("anchor weight must be > 0, was " + anchorWeight);
        }
        if (!(footWeight >= 0) || Double.isInfinite(footWeight)) {
            throw new IllegalArgumentException("foot weight must be >= 0, was " + footWeight);
        }
        if (!(interactionHorizonFrames > 0)) {
            throw new IllegalArgumentException("interaction horizon must be > 0 frames, was "
                    + interactionHorizonFrames);
        }
    }

    /**
     * The defaults: Δ = 0.1 × height, target positions, predicted warm start, λ carried, one stage,
     * inter-frame weight 1, planted feet kept with weight 1.
     */
    public static DgpSettings defaults() {
        return new DgpSettings(0.1, Double.NaN, Double.POSITIVE_INFINITY, InterFrame.POSITION,
                WarmStart.PREDICTED, true, true, 1,
                SpgOptions.defaults().withRelativeDecreaseTolerance(DEFAULT_RELATIVE_TOLERANCE)
                        .withProjectedGradientTolerance(DEFAULT_GRADIENT_TOLERANCE)
                        .withMaxIterations(DEFAULT_MAX_ITERATIONS).withMaxEvaluations(DEFAULT_MAX_EVALUATIONS),
                1.0, DEFAULT_FOOT_WEIGHT);
    }

    /** Δ in file units for a source skeleton of this height. */
    public double delta(double height) {
        return Double.isNaN(deltaUnits) ? deltaHeightFraction * height : deltaUnits;
    }

    public DgpSettings withDeltaUnits(double units) {
        return new DgpSettings(deltaHeightFraction, units, interactionHorizonFrames, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight);
    }

    public DgpSettings withInterFrame(InterFrame f) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonFrames, f, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight);
    }

    public DgpSettings withWarmStart(WarmStart w) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonFrames, interFrame, w,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight);
    }

    public DgpSettings withCarrySpectralStep(boolean carry) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonFrames, interFrame, warmStart,
                carry, transferCheck, steps, spg, anchorWeight, footWeight);
    }

    public DgpSettings withTransferCheck(boolean check) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonFrames, interFrame, warmStart,
                carrySpectralStep, check, steps, spg, anchorWeight, footWeight);
    }

    public DgpSettings withSteps(int k) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonFrames, interFrame, warmStart,
                carrySpectralStep, transferCheck, k, spg, anchorWeight, footWeight);
    }

    public DgpSettings withInteractionHorizon(double frames) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, frames, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight);
    }

    public DgpSettings withSpg(SpgOptions options) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonFrames, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, options, anchorWeight, footWeight);
    }

    /** {@code weight} > 0, or NaN for the balanced weight. */
    public DgpSettings withAnchorWeight(double weight) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonFrames, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, weight, footWeight);
    }

    /** {@code weight} ≥ 0; 0 switches the planted-feet anchors off. */
    public DgpSettings withFootWeight(double weight) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonFrames, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, weight);
    }
}
