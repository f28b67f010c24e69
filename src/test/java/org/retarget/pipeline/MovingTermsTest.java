package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.SharedBvhData;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.dgp.InterFrame;
import org.retarget.dgp.Stress;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/** The terms no free variable moves, summed apart ({@link MovingTerms}), on a real clip. */
class MovingTermsTest {

    /**
     * A leg edit holds the trunk, arms and head: σ_t of the kept terms plus the constant is the whole
     * frame's σ_t (to rounding; the constant is not 0 here, the hips' bones being edited), and the
     * free variables' gradient is the same bit for bit.
     */
    @Test
    void keptTermsPlusTheConstantAreTheWholeStressAndTheFreeGradientIsUnchanged() {
        keptTermsPlusConstantAreTheWholeStress("legs=0.8", true);
    }

    /**
     * The same on a trunk edit, whose arms and head are world-held ({@link EditReach#worldHeldJoints}):
     * they translate with the spine, so their terms are kept (moved), while the legs' are constant.
     */
    @Test
    void aTrunkEditsWorldHeldLimbsAreMovedTerms() {
        keptTermsPlusConstantAreTheWholeStress("spine=1.2", false);
    }

    private static void keptTermsPlusConstantAreTheWholeStress(String edit, boolean limbEdit) {
        Motion source = SharedBvhData.motion("cmu/05_20.bvh");
        Skeleton s = source.skeleton();
        Skeleton target = Morphology.identity(s).scaled(List.of(MorphologySpec.parse(edit))).target();
        DynDgp dgp = DynDgp.of(s, target, 0.1 * s.height(), InterFrame.POSITION).withAnchorWeight(40);
        boolean[] worldHeld = EditReach.worldHeldJoints(s, target);
        assertEquals(limbEdit, !anyOf(worldHeld), edit + ": a limb edit world-holds nothing, a trunk edit the limbs it frees");
        Stress whole = new Stress(target, worldHeld);
        Stress kept = new Stress(target, worldHeld);
        int[] columns = whole.variableColumns();
        boolean[] pinned = FrameSolver.pinnedVariables(target, columns, dgp.targetVertices(),
                EditReach.heldJoints(s, target));
        MovingTerms moving = MovingTerms.of(target, columns, pinned);
        PostureTerms posture = PostureTerms.of(target, dgp.targetVertices(), 5, PostureTerms.TRUNK_FACTOR);
        ForwardKinematics sourceFk = new ForwardKinematics(s);
        ForwardKinematics targetFk = new ForwardKinematics(target);
        double[] g = new double[columns.length];
        double[] gKept = new double[columns.length];
        double[] theta = new double[columns.length];
        double[] previous = sourceFk.compute(source.frame(99)).positions().clone();
        for (int t = 100; t < 400; t += 37) {
            double[] row = source.frame(t);
            double[] x = sourceFk.compute(row).positions().clone();
            double[] transfer = targetFk.compute(row).positions().clone();
            FrameInstance terms = posture.addTo(dgp.nextFrame(previous, x, previous, transfer), transfer);
            FrameInstance moved = moving.of(terms, transfer);
            assertTrue(moved.pairCount() < terms.pairCount() && moved.anchorCount() < terms.anchorCount(),
                    moved.pairCount() + " of " + terms.pairCount() + " pairs");
            for (int j = 0; j < columns.length; j++) {
                theta[j] = row[columns[j]] + (pinned[j] ? 0 : 0.05 * Math.sin(j + t));
            }
            whole.setFrame(terms, row);
            kept.setFrame(moved, row);
            double value = whole.valueAndGradient(theta, g);
            double split = kept.valueAndGradient(theta, gKept) + moving.constant();
            if (limbEdit) {
                assertTrue(moving.constant() > 0, "the edited hip bones make the held terms' value " + moving.constant());
            }
            assertEquals(value, split, 1e-12 * value, "frame " + t);
            for (int j = 0; j < columns.length; j++) {
                if (!pinned[j]) {
                    assertEquals(g[j], gKept[j], 0.0, "frame " + t + ", variable " + j);
                }
            }
            previous = x;
        }
    }

    private static boolean anyOf(boolean[] flags) {
        for (boolean f : flags) {
            if (f) {
                return true;
            }
        }
        return false;
    }

    /** Without held joints every term is kept: the instance itself, constant 0. */
    @Test
    void withoutHeldJointsEveryTermIsKept() {
        Motion source = SharedBvhData.motion("cmu/05_20.bvh");
        Skeleton s = source.skeleton();
        Skeleton target = Morphology.identity(s).scaled(List.of(MorphologySpec.parse("legs=0.8"))).target();
        DynDgp dgp = DynDgp.of(s, target, 0.1 * s.height(), InterFrame.POSITION);
        int[] columns = new Stress(target).variableColumns();
        MovingTerms moving = MovingTerms.of(target, columns,
                FrameSolver.pinnedVariables(target, columns, dgp.targetVertices(), null));
        double[] x = new ForwardKinematics(s).compute(source.frame(10)).positions().clone();
        double[] transfer = new ForwardKinematics(target).compute(source.frame(10)).positions().clone();
        FrameInstance terms = dgp.nextFrame(x, x, x, transfer);
        assertSame(terms, moving.of(terms, transfer));
        assertEquals(0, moving.constant());
    }
}
