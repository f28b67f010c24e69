package org.retarget.pipeline;

/** Where the solve of frame t ≥ 2 starts (frame 1 always starts from the original angles). */
public enum WarmStart {
    /** The paper's literal choice: the solution θ̂_{t−1} of the previous frame. */
    PLAIN,
    /**
     * θ̂_{t−1} + (θ_t − θ_{t−1}), the previous solution moved by the transfer's own change of angles
     * (each difference wrapped into (−π, π]): the correction c = θ̂ − θ is held constant.
     */
    PREDICTED,
    /**
     * The default: {@link #PREDICTED} plus half the last change of the correction,
     * θ̂_{t−1} + (θ_t − θ_{t−1}) + ½(c_{t−1} − c_{t−2}) — a damped second-order predictor (the full
     * step, factor 1, is unstable: it amplifies the solver's frame-to-frame error). The added term
     * is at most {@link #MAX_TREND} per angle.
     */
    EXTRAPOLATED;

    /**
     * The largest extrapolated share per angle, in radians (0.6°): the extrapolation follows the slow
     * drift of the correction; a bigger change is a jump, not a trend (unbounded, a --tolerance 3e-5
     * run of cmu/13_26 fed its own jumps forward and ended at 258× the source's acceleration).
     */
    static final double MAX_TREND = 0.01;

    /** The factor of the last change of the correction added to the prediction. */
    double correctionMomentum() {
        return this == EXTRAPOLATED ? 0.5 : 0;
    }
}
