package org.retarget.pipeline;

import java.util.OptionalDouble;
import org.retarget.dgp.InterFrame;
import org.retarget.solve.SpgOptions;

/**
 * Settings of {@link DistanceRetargeting}.
 *
 * @param deltaHeightFraction the interaction threshold Δ as a fraction of the source skeleton's
 *     height (used when {@code deltaUnits} is empty)
 * @param deltaUnits Δ in file units; empty: {@code deltaHeightFraction × height}
 * @param interactionHorizonSeconds how far ahead the interaction distance looks, in seconds of the
 *     clip ({@link #interactionHorizonFrames}; {@code Double.POSITIVE_INFINITY}: unbounded, the paper's)
 * @param interFrame the form of the inter-frame terms
 * @param warmStart where frame t ≥ 2 starts
 * @param carrySpectralStep whether the spectral step λ of frame t − 1 starts frame t (otherwise λ0
 *     of SPG2 every frame)
 * @param transferCheck whether frame t ≥ 2 starts from the transfer angles when their stress is
 *     lower than the warm start's (see {@link DistanceRetargeting})
 * @param steps K ≥ 1 chained stages with linearly interpolated bone lengths
 * @param spg the solver settings (tolerances, limits, non-monotone rule)
 * @param anchorWeight the weight of every inter-frame term (the paper: 1)
 * @param footWeight weight of the anchors that hold planted feet where the angle transfer puts
 *     them ({@link PlantedFeet}; not in the paper); 0: off, the paper's instance; empty: the
 *     inter-frame terms' weight
 * @param smoothingFrames σ in frames of the smoothing of each stage's correction over the angle
 *     transfer ({@link DeviationSmoothing}; not in the paper); 0: off
 * @param precondition whether SPG's spectral step is scaled per variable by the inverse of the
 *     kinematic diagonal of the frame's stress at its start ({@link org.retarget.dgp.Stress#kinematicDiagonal};
 *     preconditioned SPG; not in the paper; {@link #PRECONDITIONER_FLOOR})
 * @param stageChain how the stages of {@code steps > 1} feed one another
 * @param postureWeight the weight of the {@link PostureTerms} that hold every vertex near where the
 *     angle transfer puts it, on the arms, as a multiple of the balanced weight ({@link AnchorWeight});
 *     with the edit's reach the trunk's and legs' are {@link PostureTerms#TRUNK_FACTOR} times it; 0: off, the
 *     paper's instance; on one tree only (across rigs the proximal term of {@link FrameSolver} holds
 *     the transfer's angles)
 * @param editReach whether, on one tree, the joints the edit does not reach ({@link EditReach}) keep the
 *     transfer's rotations (on a trunk edit, the untouched limbs off the trunk its world rotations);
 *     off: every rotation is a variable, the paper's instance
 * @param clipFloor whether, on one tree, a clip whose intra-frame error summed over its frames is
 *     above the angle transfer's has its frames above the transfer's moved toward it
 *     ({@link ClipFloor}; not in the paper); on the last stage when it solves the one-stage instance
 *     (one stage, or guided stages), not on a chain, whose last stage has another instance
 * @param contactWeight the weight K of the {@link ContactTerms}: pairs from one hand to the other or to
 *     the head that the source has close weigh π (1 + K g c) and keep the source's distance; with
 *     them, on a trunk edit the chest keeps the transfer's world rotation near contacts
 *     ({@link ContactHold}) and the clip floor moves the frames without contact first; 0: off,
 *     the paper's instance; on one tree only
 * @param twistToTransfer whether, on one tree, each solved row's turn of a joint about its one child
 *     bone, which no distance sees, is set to the transfer's before the smoothing and the floors
 *     ({@link TwistToTransfer}; not in the paper); off: the solve's, the paper's output
 */
public record DgpSettings(double deltaHeightFraction, OptionalDouble deltaUnits, double interactionHorizonSeconds,
        InterFrame interFrame, WarmStart warmStart, boolean carrySpectralStep, boolean transferCheck, int steps,
        SpgOptions spg, AnchorWeight anchorWeight, OptionalDouble footWeight, double smoothingFrames, boolean precondition,
        StageChain stageChain, double postureWeight, boolean editReach, boolean clipFloor, double contactWeight,
        boolean twistToTransfer) {

    /**
     * Default step-decrease tolerance τ_s: a frame stops when the next step's first-order decrease
     * −⟨g, d⟩ is at most τ_s × its stress ({@link SpgOptions#stepDecreaseTolerance()}); why this value:
     * docs/dgp.md ("Solver cost").
     */
    public static final double DEFAULT_STEP_TOLERANCE = 3e-4;
    /**
     * The absolute floor of the step-decrease test in the intermediate stages of
     * {@link StageChain#GUIDED}, per unit of the frame's Σ π δ² (the stress is divided by it).
     */
    public static final double INTERMEDIATE_STAGE_FLOOR = 1e-6;
    /**
     * Diagonal entries of the kinematic curvature below this fraction of the frame's largest are
     * raised to it before the preconditioner inverts them: the light joints (fingers, toes) keep the
     * unscaled step, so directions the distances barely see do not move by noise times a large scale.
     */
    public static final double PRECONDITIONER_FLOOR = 0.1;
    /**
     * Default weight of the inter-frame terms: 3.5 × the balanced weight (41 on a CMU skeleton); at
     * the paper's 1 the output jitters (docs/dgp.md, "Jitter").
     */
    public static final AnchorWeight DEFAULT_ANCHOR_WEIGHT = AnchorWeight.balanced(3.5);
    /**
     * Default weight of the posture terms on the arms: 0.1 × the balanced weight (each inter-frame
     * term has 3.5 ×; with the edit's reach the trunk's and legs' 1 ×); lighter ones let whole-body pairs bend the torso,
     * heavier ones pull the hands toward the transfer's (measurements: docs/quality.md).
     */
    public static final double DEFAULT_POSTURE_WEIGHT = 0.1;
    /**
     * Default weight K of the contact pairs: a pair from one hand to the other or to the head that
     * the source has within Δ weighs π (1 + K g), g the pair's share of its part pair (at most 1 between the hands, up to 3 between a hand of few vertices and the head; 2 for the parts' top joints), and keeps the source's distance ({@link ContactTerms};
     * measurements: docs/quality.md).
     */
    public static final double DEFAULT_CONTACT_WEIGHT = 100;
    /**
     * Default horizon of the interaction distance, in seconds: a pair counts as interacting when the
     * source's relative motion, continued for at most this long, brings it within Δ. Unbounded, any
     * pair whose line of motion passes within Δ counts however slowly it moves, and where the source
     * barely moves the direction of that motion turns from frame to frame (docs/quality.md, "The
     * interaction distance's horizon").
     */
    public static final double DEFAULT_INTERACTION_HORIZON_SECONDS = 1;
    /** Default σ of the correction's smoothing, in frames ({@link DeviationSmoothing}; 0 would be off). */
    public static final double DEFAULT_SMOOTHING_FRAMES = 1;
    /** Default projected-gradient tolerance ε (rarely the binding stop: the stress is flat). */
    public static final double DEFAULT_GRADIENT_TOLERANCE = 1e-8;
    /** Default iteration limit per frame and stage. */
    public static final int DEFAULT_MAX_ITERATIONS = 200;
    /** Default evaluation limit per frame and stage. */
    public static final int DEFAULT_MAX_EVALUATIONS = 400;

    public DgpSettings {
        if (steps < 1) {
            throw new IllegalArgumentException("steps must be >= 1, was " + steps);
        }
        if (deltaUnits.isEmpty() && !(deltaHeightFraction >= 0)) {
            throw new IllegalArgumentException("delta fraction must be >= 0, was " + deltaHeightFraction);
        }
        if (deltaUnits.isPresent() && !(deltaUnits.getAsDouble() >= 0)) {
            throw new IllegalArgumentException("delta must be >= 0, was " + deltaUnits.getAsDouble());
        }
        if (anchorWeight == null) {
            throw new IllegalArgumentException("anchor weight missing");
        }
        if (footWeight.isPresent() && !(footWeight.getAsDouble() >= 0 && footWeight.getAsDouble() < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("foot weight must be >= 0, was " + footWeight.getAsDouble());
        }
        if (!(smoothingFrames >= 0) || Double.isInfinite(smoothingFrames)) {
            throw new IllegalArgumentException("smoothing must be >= 0 frames, was " + smoothingFrames);
        }
        if (!(postureWeight >= 0) || Double.isInfinite(postureWeight)) {
            throw new IllegalArgumentException("posture weight must be >= 0, was " + postureWeight);
        }
        if (!(contactWeight >= 0) || Double.isInfinite(contactWeight)) {
            throw new IllegalArgumentException("contact weight must be >= 0, was " + contactWeight);
        }
        if (!(interactionHorizonSeconds > 0)) {
            throw new IllegalArgumentException("interaction horizon must be > 0 s, was "
                    + interactionHorizonSeconds);
        }
    }

    /**
     * The defaults: Δ = 0.1 × height, target positions, extrapolated warm start, λ carried, no
     * transfer check, one stage (guided when more), step-decrease stop 3e-4, preconditioned,
     * inter-frame weight 3.5 × balanced, planted feet kept with the same weight, the correction
     * smoothed over σ = 1 frame, and on one tree posture terms of 0.1 × balanced, only the joints the
     * edit reaches free, the clip floor at the transfer, the contact pairs of weight 100 and the turn
     * no distance sees at the transfer's.
     */
    public static DgpSettings defaults() {
        return new DgpSettings(0.1, OptionalDouble.empty(), DEFAULT_INTERACTION_HORIZON_SECONDS, InterFrame.POSITION,
                WarmStart.EXTRAPOLATED, true, false, 1,
                SpgOptions.defaults().withStepDecreaseTolerance(DEFAULT_STEP_TOLERANCE)
                        .withProjectedGradientTolerance(DEFAULT_GRADIENT_TOLERANCE)
                        .withMaxIterations(DEFAULT_MAX_ITERATIONS).withMaxEvaluations(DEFAULT_MAX_EVALUATIONS),
                DEFAULT_ANCHOR_WEIGHT, OptionalDouble.empty(), DEFAULT_SMOOTHING_FRAMES, true, StageChain.GUIDED,
                DEFAULT_POSTURE_WEIGHT, true, true, DEFAULT_CONTACT_WEIGHT, true);
    }

    /**
     * These settings with the paper's literal choices wherever the defaults depart from them: the
     * unscaled inter-frame distance, the plain warm start, SPG2's initial step on every frame,
     * inter-frame weight 1, an unbounded horizon of the interaction distance, no planted-feet terms, no smoothing, no transfer check, no
     * preconditioning, chained stages, no posture terms, every joint free, no clip floor, no contact
     * pairs, the solve's turn about each bone. Δ, the stop rule, the limits and the number of stages are kept (the paper gives no stop
     * rule; an absolute tolerance is never met on this stress, METHOD.md §3).
     */
    public DgpSettings paperLiteral() {
        return withInterFrame(InterFrame.DISTANCE_UNSCALED).withInteractionHorizon(Double.POSITIVE_INFINITY)
                .withWarmStart(WarmStart.PLAIN).withCarrySpectralStep(false)
                .withAnchorWeight(AnchorWeight.of(1)).withFootWeight(0).withSmoothingFrames(0).withTransferCheck(false)
                .withPrecondition(false).withStageChain(StageChain.CHAINED).withPostureWeight(0).withEditReach(false)
                .withClipFloor(false).withContactWeight(0).withTwistToTransfer(false);
    }

    /** Δ in file units for a source skeleton of this height. */
    public double delta(double height) {
        return deltaUnits.orElse(deltaHeightFraction * height);
    }

    public DgpSettings withDeltaUnits(double units) {
        return new DgpSettings(deltaHeightFraction, OptionalDouble.of(units), interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight,
                smoothingFrames, precondition, stageChain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    public DgpSettings withInterFrame(InterFrame f) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, f, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight,
                smoothingFrames, precondition, stageChain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    public DgpSettings withWarmStart(WarmStart w) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, w,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight,
                smoothingFrames, precondition, stageChain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    public DgpSettings withCarrySpectralStep(boolean carry) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carry, transferCheck, steps, spg, anchorWeight, footWeight, smoothingFrames, precondition, stageChain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    public DgpSettings withTransferCheck(boolean check) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, check, steps, spg, anchorWeight, footWeight,
                smoothingFrames, precondition, stageChain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    public DgpSettings withSteps(int k) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, k, spg, anchorWeight, footWeight,
                smoothingFrames, precondition, stageChain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    /**
     * The horizon in frames of a clip of {@code frameTimeSeconds} a frame (positive: a horizon too
     * short to show in a double is the least one); unbounded for a frame time that is not a positive
     * number.
     */
    public double interactionHorizonFrames(double frameTimeSeconds) {
        return frameTimeSeconds > 0 ? Math.max(interactionHorizonSeconds / frameTimeSeconds, Double.MIN_VALUE)
                : Double.POSITIVE_INFINITY;
    }

    public DgpSettings withInteractionHorizon(double seconds) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, seconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight,
                smoothingFrames, precondition, stageChain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    public DgpSettings withSpg(SpgOptions options) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, options, anchorWeight, footWeight,
                smoothingFrames, precondition, stageChain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    public DgpSettings withAnchorWeight(AnchorWeight weight) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, weight, footWeight,
                smoothingFrames, precondition, stageChain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    /** The inter-frame weight {@code weight} > 0. */
    public DgpSettings withAnchorWeight(double weight) {
        return withAnchorWeight(AnchorWeight.of(weight));
    }

    /** The planted-feet anchors' weight {@code weight} ≥ 0; 0 switches them off. */
    public DgpSettings withFootWeight(double weight) {
        return withFootWeight(OptionalDouble.of(weight));
    }

    /** The planted-feet anchors weighted as the inter-frame terms (the default). */
    public DgpSettings withFootWeightOfTheInterFrameTerms() {
        return withFootWeight(OptionalDouble.empty());
    }

    private DgpSettings withFootWeight(OptionalDouble weight) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, weight,
                smoothingFrames, precondition, stageChain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    /** The planted-feet anchors' weight where the inter-frame terms weigh {@code anchorWeight}. */
    public double footWeight(double anchorWeight) {
        return footWeight.orElse(anchorWeight);
    }

    /** σ ≥ 0 frames of the {@link DeviationSmoothing}; 0 switches it off. */
    public DgpSettings withSmoothingFrames(double frames) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight,
                frames, precondition, stageChain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    /** Whether the spectral step is scaled by the inverse kinematic diagonal (see {@link #precondition()}). */
    public DgpSettings withPrecondition(boolean on) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight,
                smoothingFrames, on, stageChain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    public DgpSettings withStageChain(StageChain chain) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight,
                smoothingFrames, precondition, chain, postureWeight, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    /** {@code multiple} ≥ 0 of the balanced weight for the {@link PostureTerms}; 0 switches them off. */
    public DgpSettings withPostureWeight(double multiple) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight,
                smoothingFrames, precondition, stageChain, multiple, editReach, clipFloor, contactWeight, twistToTransfer);
    }

    /** Whether the joints the edit does not reach keep the transfer's rotations (see {@link #editReach()}). */
    public DgpSettings withEditReach(boolean on) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight,
                smoothingFrames, precondition, stageChain, postureWeight, on, clipFloor, contactWeight, twistToTransfer);
    }

    /** The contact pairs' weight K ≥ 0 (see {@link #contactWeight()}); 0 switches them off. */
    public DgpSettings withContactWeight(double k) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight,
                smoothingFrames, precondition, stageChain, postureWeight, editReach, clipFloor, k, twistToTransfer);
    }

    /** Whether a clip whose residual is above the transfer's is floored at it (see {@link #clipFloor()}). */
    public DgpSettings withClipFloor(boolean on) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight,
                smoothingFrames, precondition, stageChain, postureWeight, editReach, on, contactWeight, twistToTransfer);
    }

    /** Whether the turn no distance sees is set to the transfer's after each solve (see {@link #twistToTransfer()}). */
    public DgpSettings withTwistToTransfer(boolean on) {
        return new DgpSettings(deltaHeightFraction, deltaUnits, interactionHorizonSeconds, interFrame, warmStart,
                carrySpectralStep, transferCheck, steps, spg, anchorWeight, footWeight,
                smoothingFrames, precondition, stageChain, postureWeight, editReach, clipFloor, contactWeight, on);
    }
}
