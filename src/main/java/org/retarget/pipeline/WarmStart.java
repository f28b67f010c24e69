package org.retarget.pipeline;

/** Where the solve of frame t ≥ 2 starts (frame 1 always starts from the original angles). */
public enum WarmStart {
    /** The paper's literal choice: the solution θ̂_{t−1} of the previous frame. */
    PLAIN,
    /**
     * The default: θ̂_{t−1} + (θ_t − θ_{t−1}), the previous solution moved by the source's own change
     * of angles (each difference wrapped into (−π, π]); cures most of the jitter of the plain start
     * and halves the cost (METHOD.md §3, measured notes).
     */
    PREDICTED
}
