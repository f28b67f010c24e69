package org.retarget.pipeline;

import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.Motion;

/**
 * A retargeting method: moves a motion recorded on {@code morphology.source()} to
 * {@code morphology.target()} (same tree, other offsets). Implementations: {@link AngleTransfer};
 * the distance-based method plugs in the same way. Must be safe to call from several threads at
 * once (batches run files in parallel), i.e. keep per-call state local.
 */
@FunctionalInterface
public interface Retargeter {
    Retargeted retarget(Motion source, Morphology morphology);
}
