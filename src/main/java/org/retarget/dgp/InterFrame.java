package org.retarget.dgp;

/**
 * The form of the inter-frame terms that tie vertex u at frame t to its already solved position
 * x̂_u^{t−1} (Section IV, δ for u = v and q = t − 1; priority 1).
 *
 * <p>With the source displacement split into the root's part and the rest,
 * <pre>
 *   D_u = (x̂_root^t − x̂_root^{t−1}) + λ_u · ((x_u^t − x_root^t) − (x_u^{t−1} − x_root^{t−1})),
 *   λ_u = τ̂_{root,u} / τ_{root,u}      (the lever-arm ratio),
 * </pre>
 * where x̂_root is the target's root position (its translation channels, copied or scaled as
 * {@code --root-translation} says) and x the source motion: uniform scaling of every bone by s with
 * the root translation scaled by s makes x̂ = s·x, D_u = s·(x_u^t − x_u^{t−1}), and the transferred
 * angles satisfy every term exactly.
 */
public enum InterFrame {
    /**
     * The default: distance 0 to the predicted position x̂_u^{t−1} + D_u. Fixes the direction of the
     * step, so successive frames cannot zig-zag (METHOD.md §3, measured notes).
     */
    POSITION,
    /**
     * The paper's inter-frame distance, scaled: ‖x_u^t − x̂_u^{t−1}‖ = ‖D_u‖. Any point of that sphere
     * satisfies it.
     */
    DISTANCE,
    /**
     * The paper's literal reading: ‖x_u^t − x̂_u^{t−1}‖ = ‖x_u^t − x_u^{t−1}‖ of the source, not scaled
     * to the target body.
     */
    DISTANCE_UNSCALED
}
