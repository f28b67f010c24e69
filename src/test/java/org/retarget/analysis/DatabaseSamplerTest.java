package org.retarget.analysis;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.represent.AncestorChains;
import org.retarget.represent.AncestorRule;
import org.retarget.skeleton.Motion;

class DatabaseSamplerTest {
    static final List<String> FILES = List.of("cmu/01_02_25frames.bvh", "cmu/02_02_javabvhparser.bvh",
            "other/snu/eunhoj_sample-walk_15joints.bvh");

    /** The database of the given shared files (keyed by their relative paths). */
    static AngleDatabase sample(SamplingOptions options, List<String> files) {
        DatabaseSampler sampler = DatabaseSampler.with(options);
        for (String f : files) {
            Path p = SharedBvhData.file(f);
            sampler.add(f, BvhReader.read(p).motion());
        }
        return sampler.database();
    }

    @Test
    void histogramCountsEqualTheSampleSizeOfEveryJoint() throws IOException {
        AngleDatabase db = sample(new SamplingOptions(0.3, 3, 7, 2, AncestorRule.SKIP_ZERO_LENGTH), FILES);
        assertEquals(3, db.files());
        long frames = 0;
        for (String f : FILES) {
            frames += SharedBvhData.motion(f).frameCount();
        }
        assertEquals(frames, db.frames());
        for (int r = 0; r < 3; r++) {
            // about 30 % of the frames, well within 5 standard deviations
            double expected = 0.3 * frames;
            assertTrue(Math.abs(db.sampledFrames(r) - expected) < 5 * Math.sqrt(frames * 0.3 * 0.7),
                    "repeat " + r + " drew " + db.sampledFrames(r));
        }
        // the three files share LeftHand: its samples are the frames drawn from all
        JointStatistics hand = db.joint("LeftHand").orElseThrow();
        assertEquals(3, hand.files());
        assertEquals(db.sampledFrames(0), hand.samples());
        assertEquals(2, db.joint("LThumb_End").orElseThrow().files(), "only the CMU files have LThumb");
        assertEquals("LeftForeArm", hand.angleVertex());
        for (JointStatistics j : db.joints().values()) {
            for (AngleHistogram h : j.histograms()) {
                long sum = 0;
                for (int k = 0; k < h.nonEmpty(); k++) {
                    sum += h.countAt(k);
                }
                assertEquals(h.total(), sum);
                assertTrue(h.coverage() >= 0 && h.coverage() <= 1);
            }
            assertTrue(j.samples() <= db.sampledFrames(0));
            double tv = j.meanTotalVariation(1);
            assertTrue(tv >= 0 && tv <= 1, j.name() + " " + tv);
        }
        // on the 15-joint SNU skeleton Head (Hips, Spine, Head) is in R: only the CMU frames count
        assertTrue(db.joint("Head").orElseThrow().samples() < db.sampledFrames(0));
        assertEquals(2, db.joint("Head").orElseThrow().files());
    }

    @Test
    void theWholeSampleCountsEveryFrameOfEveryDefinedJoint() throws IOException {
        AngleDatabase db = sample(new SamplingOptions(1.0, 2, 1, 5, AncestorRule.SKIP_ZERO_LENGTH), FILES.subList(0, 1));
        Motion m = SharedBvhData.motion(FILES.get(0));
        AncestorChains chains = AncestorChains.of(m.skeleton(), AncestorRule.SKIP_ZERO_LENGTH);
        int defined = 0;
        for (int v = 0; v < m.skeleton().vertexCount(); v++) {
            if (chains.anglesDefined(v)) {
                defined++;
                assertEquals(25, db.joint(m.skeleton().name(v)).orElseThrow().samples());
            }
        }
        assertEquals(defined, db.joints().size());
        assertEquals(21, defined, "28 vertices outside R, 7 of them zero-length (LeftShoulder, Neck, ...)");
        // two repeats of the whole sample are identical
        for (JointStatistics j : db.joints().values()) {
            assertEquals(0.0, j.meanTotalVariation(1));
        }
    }

    @Test
    void theSameSeedDrawsTheSameSampleInAnyFileOrderAndAnotherDoesNot() throws IOException {
        SamplingOptions a = new SamplingOptions(0.1, 1, 42, 2, AncestorRule.SKIP_ZERO_LENGTH);
        SamplingOptions b = new SamplingOptions(0.1, 1, 43, 2, AncestorRule.SKIP_ZERO_LENGTH);
        AngleDatabase x = sample(a, FILES);
        AngleDatabase y = sample(a, List.of(FILES.get(2), FILES.get(0), FILES.get(1)));
        AngleDatabase z = sample(b, FILES);
        AngleHistogram hx = x.joint("LeftHand").orElseThrow().histogram();
        assertEquals(0.0, hx.totalVariation(y.joint("LeftHand").orElseThrow().histogram()));
        assertTrue(hx.totalVariation(z.joint("LeftHand").orElseThrow().histogram()) > 0);
    }

    @Test
    void aDatabaseSurvivesWritingAndReading(@TempDir Path dir) throws IOException {
        AngleDatabase db = sample(new SamplingOptions(0.5, 2, 3, 2, AncestorRule.SKIP_ZERO_LENGTH), FILES);
        db.write(dir);
        AngleDatabase back = AngleDatabase.read(dir);
        assertEquals(db.joints().keySet(), back.joints().keySet());
        for (JointStatistics j : db.joints().values()) {
            JointStatistics k = back.joint(j.name()).orElseThrow();
            assertEquals(j.samples(), k.samples());
            assertEquals(0.0, j.histogram().totalVariation(k.histogram()));
            assertEquals(j.angleVertex(), k.angleVertex());
        }
        List<String> summary = Files.readAllLines(dir.resolve("summary.csv"));
        assertEquals(1 + db.joints().size(), summary.size());
        assertTrue(summary.get(0).startsWith("joint,angle_vertex,files,samples,non_empty_bins,bins,coverage,tv_mean"));
    }
}
