package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhFile;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.BvhWriter;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * What the retargeters write for joints whose position channels were read as added to the OFFSET
 * ({@code bvh.PositionReading}) reads back, under the default reading, as the motion written: on
 * MakeHuman's T-pose with edits, onto its skeleton with {@code upperleg01.R}'s OFFSET turned (as
 * {@code --target-skeleton} does), and on {@code bvh/still_root_hips_near_zero.bvh} (a still
 * {@code joint_Root} above a {@code Hips} with OFFSET 0 94 0 whose channels are about 0, the
 * translated joint).
 */
class AddedPositionsOutputTest {
    private static final String MAKEHUMAN = "other/makehuman/mh_tpose.bvh";
    private static final String STILL_ROOT = "still_root_hips_near_zero.bvh";

    /** Writes {@code written} as the CLI does (all places), reads it back by default and compares every frame's FK. */
    private static List<String> assertReadsBackAsWritten(Motion written, BvhFile source, String what)
            throws IOException {
        List<String> warnings = new ArrayList<>();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        BvhWriter.withDecimals(BvhWriter.MAX_DECIMALS).keeping(source).warningsTo(warnings::add).write(written, out);
        Motion back = BvhReader.parse(what, out.toByteArray()).motion();
        Skeleton s = written.skeleton();
        double height = s.height();
        ForwardKinematics here = new ForwardKinematics(s);
        ForwardKinematics there = new ForwardKinematics(back.skeleton());
        for (int t = 0; t < written.frameCount(); t++) {
            double[] x = here.compute(written.frame(t)).positions().clone();
            double[] y = there.compute(back.frame(t)).positions();
            for (int i = 0; i < x.length; i++) {
                assertEquals(x[i], y[i], 1e-9 * height, what + ": frame " + t + ", " + s.name(i / 3));
            }
        }
        return warnings;
    }

    private static Morphology edited(Skeleton s, String... specs) {
        List<MorphologySpec> list = new ArrayList<>();
        for (String spec : specs) {
            list.add(MorphologySpec.parse(spec));
        }
        return Morphology.identity(s).scaled(list);
    }

    private static BvhFile stillRoot() throws IOException {
        try (InputStream in = AddedPositionsOutputTest.class.getResourceAsStream("/bvh/" + STILL_ROOT)) {
            return BvhReader.parse(STILL_ROOT, in.readAllBytes());
        }
    }

    @Test
    void editsOfTheMakeHumanTPoseReadBackAsWritten() throws IOException {
        BvhFile file = BvhReader.read(SharedBvhData.file(MAKEHUMAN));
        Motion m = file.motion();
        AngleTransfer transfer = AngleTransfer.of(RootTranslation.COPY, 1);
        for (String[] edit : new String[][] {{"arms=1.2"}, {"legs=0.8"}, {"spine=1.3", "upperleg01.R=0.5"}}) {
            Morphology morphology = edited(m.skeleton(), edit);
            String what = String.join(" ", edit);
            assertEquals(List.of(), assertReadsBackAsWritten(transfer.transfer(m, morphology), file, what));
            assertEquals(List.of(), assertReadsBackAsWritten(AngleTransfer.of(RootTranslation.SCALE, 1)
                    .transfer(m, morphology), file, what + ", root scaled"));
        }
        Motion dgp = DistanceRetargeting.of(DgpSettings.defaults(), transfer)
                .run(m, edited(m.skeleton(), "arms=1.2"), i -> { }).output();
        assertEquals(List.of(), assertReadsBackAsWritten(dgp, file, "dgp arms=1.2"));
    }

    /**
     * {@code --target-skeleton} with {@code upperleg01.R}'s OFFSET moved 0.4 up: its translation is
     * the target's OFFSET plus the read amount, written as that amount (about 0), not the
     * translation along the clip's OFFSET less the target's (0.4 off: read back replacing, the right
     * leg moved 1.14).
     */
    @Test
    void ontoAMakeHumanSkeletonWithAnotherOffsetReadsBackAsWritten() throws IOException {
        BvhFile file = BvhReader.read(SharedBvhData.file(MAKEHUMAN));
        Motion m = file.motion();
        Skeleton s = m.skeleton();
        int leg = s.indexOf("upperleg01.R");
        double[] offsets = s.offsets();
        offsets[3 * leg + 1] += 0.4;
        Morphology onto = Morphology.identity(s).withOffsetsOf(s.withOffsets(offsets), "mod");
        AngleTransfer transfer = AngleTransfer.of(RootTranslation.COPY, 1);
        Motion out = transfer.transfer(m, onto);
        assertEquals(List.of(), assertReadsBackAsWritten(out, file, "onto mod"));
        int y = s.channelStart(leg) + 1;
        assertEquals(offsets[3 * leg + 1] + onto.factor(leg) * (m.value(0, y) - s.offset(leg, 1)), out.value(0, y),
                1e-15, "the target's OFFSET plus the scaled amount");
        Motion dgp = DistanceRetargeting.of(DgpSettings.defaults(), transfer).run(m, onto, i -> { }).output();
        assertEquals(List.of(), assertReadsBackAsWritten(dgp, file, "dgp onto mod"));
    }

    /**
     * The translated joint read as added ({@code Hips} under a still root), its translation scaled
     * with the hip height: written as the translation (76, not 76 − 94), with a warning; copied, it
     * stays in the added form.
     */
    @Test
    void aTranslatedJointMovedOffItsOffsetIsWrittenReplacing() throws IOException {
        BvhFile file = stillRoot();
        Motion m = file.motion();
        assertTrue(m.skeleton().positionsAddedToOffset(m.skeleton().indexOf("Hips")));
        Morphology legs = edited(m.skeleton(), "legs=0.8");
        List<String> scaled = assertReadsBackAsWritten(AngleTransfer.of(RootTranslation.SCALE, 1)
                .transfer(m, legs), file, "legs=0.8, root scaled");
        assertEquals(List.of("1 joint below the root whose position channels were read as added to the OFFSET"
                + " (Hips) has them written as the translation, replacing the OFFSET, as the output moves it"
                + " off the OFFSET: read back by default as written, but readers that add the channels to the"
                + " OFFSET (MakeHuman, three.js) place it elsewhere"), scaled);
        assertEquals(List.of(), assertReadsBackAsWritten(AngleTransfer.of(RootTranslation.COPY, 1)
                .transfer(m, legs), file, "legs=0.8, root copied"));
        Motion dgp = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.SCALE, 1))
                .run(m, legs, i -> { }).output();
        assertFalse(assertReadsBackAsWritten(dgp, file, "dgp legs=0.8, root scaled").isEmpty());
    }
}
