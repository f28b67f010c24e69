package org.retarget.pipeline;

/** How the K stages of {@code --steps K} ({@link DgpSettings#steps()}) feed one another. */
public enum StageChain {
    /**
     * The paper's: stage i retargets stage i − 1's output onto the stage-i skeleton, its instance
     * built from that output, every stage solved to the full tolerance.
     */
    CHAINED,
    /**
     * The default: stages 1…K − 1 are chained as the paper's, but solved only until a step would
     * lower the stress by less than {@link DgpSettings#INTERMEDIATE_STAGE_FLOOR} of the frame's Σ π δ²;
     * stage K solves the one-stage instance (source → target), each frame started from stage
     * K − 1's solution moved as the warm start moves it. The path picks the basin; the last stage
     * fits the distances of the source, so the intermediate stages' slack does not reach the targets.
     */
    GUIDED
}
