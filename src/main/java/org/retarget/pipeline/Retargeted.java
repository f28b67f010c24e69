package org.retarget.pipeline;

import java.util.OptionalDouble;
import org.retarget.skeleton.Motion;

/**
 * The result of one {@link Retargeter} call.
 *
 * @param motion            the motion on the target skeleton
 * @param residual          the method's scale-free distance residual of the output, when the
 *                          method measures one (METHOD.md §3); empty for angle transfer
 * @param transferResidual  the same figure for plain angle transfer on the same input, for
 *                          comparison; empty when not measured
 */
public record Retargeted(Motion motion, OptionalDouble residual, OptionalDouble transferResidual) {

    /** A result without figures. */
    public static Retargeted of(Motion motion) {
        return new Retargeted(motion, OptionalDouble.empty(), OptionalDouble.empty());
    }
}
