package org.retarget.pipeline;

import org.retarget.skeleton.Motion;

/**
 * The result of {@link DistanceRetargeting#retarget}: the retargeted motion, the angle-transfer
 * baseline on the same target, what happened per frame, and the summary figures.
 */
public record DgpRun(Motion output, Motion transfer, FrameLog frames, RunSummary summary) {
}
