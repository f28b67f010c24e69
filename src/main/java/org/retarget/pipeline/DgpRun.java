package org.retarget.pipeline;

import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.Motion;

/**
 * The result of {@link DistanceRetargeting#retarget}: the retargeted motion, the angle-transfer
 * baseline on the same target, what happened per frame, the summary figures, and the vertex
 * correspondence from the source to the output's skeleton (the identity on one tree).
 */
public record DgpRun(Motion output, Motion transfer, FrameLog frames, RunSummary summary, Correspondence map) {
}
