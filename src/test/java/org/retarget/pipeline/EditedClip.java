package org.retarget.pipeline;

import java.util.List;
import org.retarget.bvh.SharedBvhData;
import org.retarget.dgp.DynDgp;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * A shared real clip under one edit with the default settings, as a one-stage run on one tree sets it
 * up: the transfer, the instance (its anchor weight resolved), the edit's held joints and a frame solver.
 */
record EditedClip(Motion motion, Skeleton source, Skeleton target, Motion transfer, DgpSettings settings,
        DynDgp dgp, boolean[] held, FrameSolver solver) {

    static EditedClip of(String sharedPath, String edit) {
        Motion m = SharedBvhData.motion(sharedPath);
        Skeleton s = m.skeleton();
        Morphology morphology = Morphology.identity(s).scaled(List.of(MorphologySpec.parse(edit)));
        Skeleton t = morphology.target();
        Motion transfer = AngleTransfer.of(RootTranslation.COPY, 1).transfer(m, morphology);
        DgpSettings settings = DgpSettings.defaults();
        DynDgp dgp = DynDgp.of(s, t, settings.delta(s.height()), settings.interFrame(), settings.interactionHorizonFrames(m.frameTimeSeconds()));
        dgp = dgp.withAnchorWeight(settings.anchorWeight().resolve(dgp));
        boolean[] held = EditReach.heldJoints(s, t);
        FrameSolver solver = new FrameSolver(settings, settings.spg(), t, dgp.targetVertices(), false, held, null);
        return new EditedClip(m, s, t, transfer, settings, dgp, held, solver);
    }

    /** The solver's variables' channels. */
    int[] columns() {
        return solver.columns();
    }

    /** Per variable of {@link #columns()}, whether the edit pins it at the transfer's angle. */
    boolean[] pinned() {
        return FrameSolver.pinnedVariables(target, columns(), dgp.targetVertices(), held);
    }
}
