package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/** What no pair pins keeps its rest pose; --steps across rigs; the character's hierarchy out. */
class CrossRigPipelineTest {
    private static final Path DATA = Path.of("../shared/data/bvh");

    private static Path file(String name) {
        Path p = DATA.resolve(name);
        Assumptions.assumeTrue(Files.isRegularFile(p), "skipped: shared test data absent (" + p + ")");
        return p;
    }

    @Test
    void jointsWithNothingMappedBelowKeepTheirRestPoseRelativeToTheirParent() {
        Motion clip = BvhReader.read(file("cmu/05_20.bvh")).motion().frames(0, 120);
        Skeleton rokoko = BvhReader.readSkeleton(file("other/rokoko/animdrawings_rokoko_jesse_dance.bvh"));
        Correspondence map = Correspondence.automatic(clip.skeleton(), rokoko);
        Morphology onto = Morphology.onto(map);
        AngleTransfer transfer = AngleTransfer.of(RootTranslation.COPY, 1);
        Motion base = transfer.transfer(clip, onto);
        Motion dgp = DistanceRetargeting.of(DgpSettings.defaults(), transfer).run(clip, onto, done -> { }).output();
        boolean[] below = new boolean[rokoko.vertexCount()];
        for (int v = 0; v < rokoko.vertexCount(); v++) {
            if (map.sourceOf(v) >= 0) {
                for (int p = rokoko.parent(v); p >= 0; p = rokoko.parent(p)) {
                    below[p] = true;
                }
            }
        }
        int free = 0;
        for (int v = 0; v < rokoko.vertexCount(); v++) {
            if (rokoko.isEndSite(v) || map.sourceOf(v) >= 0 || below[v]) {
                continue;
            }
            free++;
            for (int k = 0; k < rokoko.channelCount(v); k++) {
                if (!rokoko.channel(v, k).isRotation()) {
                    continue;
                }
                int c = rokoko.channelStart(v) + k;
                for (int t = 0; t < clip.frameCount(); t++) {
                    assertEquals(0, base.value(t, c), 1e-12, rokoko.name(v) + " in the transfer");
                    assertEquals(base.value(t, c), dgp.value(t, c), 1e-12, rokoko.name(v) + " in dgp");
                }
            }
        }
        // the Rokoko rig's fingers (index, ring, pinky, thumb chains) are unmapped from CMU's hand
        assertTrue(free >= 20, "unmapped leaf joints: " + free);
    }

    @Test
    void stagesAcrossRigsEndOnTheCharacter() {
        Motion clip = BvhReader.read(file("cmu/13_26_gzcommon.bvh")).motion().frames(0, 90);
        Skeleton lafan = BvhReader.readSkeleton(file("other/lafan1/bvhio_file1_lafan1.bvh"));
        Correspondence map = Correspondence.automatic(clip.skeleton(), lafan);
        DgpRun run = DistanceRetargeting.of(DgpSettings.defaults().withSteps(3), AngleTransfer.of(RootTranslation.COPY, 1))
                .run(clip, Morphology.onto(map), done -> { });
        assertEquals(3, run.summary().stages());
        assertTrue(Correspondence.sameTree(lafan, run.output().skeleton()));
        assertEquals(0, run.summary().maxBoneLengthError(), 1e-9 * lafan.height());
        assertTrue(Double.isFinite(run.summary().residual()) && run.summary().residual() < 0.2,
                "residual " + run.summary().residual());
        // the proportioned character has the character's tree and the clip's bone path lengths
        Skeleton proportioned = DistanceRetargeting.proportioned(map);
        assertTrue(Correspondence.sameTree(lafan, proportioned));
        int hips = lafan.indexOf("Hips");
        int foot = lafan.indexOf("LeftFoot");
        assertEquals(clip.skeleton().pathLengthDown(clip.skeleton().indexOf("Hips"), clip.skeleton().indexOf("LeftFoot")),
                proportioned.pathLengthDown(hips, foot), 1e-9 * clip.skeleton().height());
    }
}
