package org.retarget.analysis.plot;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.retarget.analysis.ContactOptions;
import org.retarget.analysis.ContactSpan;
import org.retarget.analysis.Contacts;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/** The viewer page's data and structure, read back without a browser. */
class ViewerPageTest {
    private static final String CMU = "cmu/13_26_gzcommon.bvh";
    private static final String LAFAN = "other/lafan1/bvhio_file1_lafan1.bvh";
    private static final Path DEMO = Path.of("testdata/demo_contact.bvh");
    private static final ViewerPage.Options OPTIONS = new ViewerPage.Options(false, 1, ContactOptions.defaults());

    private static Motion read(String relative) {
        return BvhReader.read(SharedBvhData.file(relative)).motion();
    }

    private static ViewerPages page(List<ViewerPage.Clip> clips, ViewerPage.Options options) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ViewerPage.write(clips, options, out);
        return ViewerPages.parse(out.toString(StandardCharsets.UTF_8));
    }

    private static ViewerPage.Clip clip(String label, Motion m) {
        return new ViewerPage.Clip(label + ".bvh", label, m, ViewerPage.Feet.NONE);
    }

    @ParameterizedTest
    @ValueSource(strings = {CMU, LAFAN, "other/lo-th/avatarlab_walk_daz6ch.bvh", "other/misc/trucomanx_sample_6ch_LeftHip.bvh",
        "other/lo-th/olympe_dancing41-1_mixed_orders.bvh", "other/quadruped_dog/rubtsov_mann_dog_D1_010_KAN01_002.bvh",
        "other/sfu/edinm_sfu_0008_ChaCha001.bvh"})
    void packedChannelsDecodeToTheMotionBitForBit(String file) {
        Motion m = read(file);
        PackedChannels packed = PackedChannels.of(m);
        double[] decoded = PackedChannels.decode(packed.bytes(), m.frameCount(), packed.decimals(),
                PackedChannels.rotationColumns(m.skeleton()));
        assertBitsEqual(m.values(), decoded, file);
    }

    @Test
    void aCmuClipPacksToUnderTwoBytesAValue() {
        Motion m = read(CMU);
        PackedChannels packed = PackedChannels.of(m);
        // CMU writes 4 decimals of degrees (2 of positions): every channel is integers, none raw
        assertTrue(Arrays.stream(packed.decimals()).allMatch(d -> d >= 0 && d <= 4), Arrays.toString(packed.decimals()));
        double perValue = packed.size() / (double) (m.frameCount() * m.skeleton().channelCount());
        // second differences of 4-decimal degrees at 120 frames/s: 1.7 bytes (base64 in the page: 2.3)
        assertTrue(perValue < 2, "bytes per value " + perValue);
    }

    @Test
    void computedValuesAreStoredAsRawDoublesAndStillDecodeExactly() {
        Motion m = read("other/lo-th/avatarlab_walk_daz6ch.bvh");
        double[] values = m.values();
        for (int i = 0; i < values.length; i++) {
            values[i] = values[i] / 3 + 1e-9 * i;
        }
        Motion computed = Motion.ofOwned(m.skeleton(), m.frameTimeSeconds(), m.frameCount(), values);
        PackedChannels packed = PackedChannels.of(computed);
        assertTrue(Arrays.stream(packed.decimals()).filter(d -> d < 0).count() > values.length / m.frameCount() / 2,
                Arrays.toString(packed.decimals()));
        double[] decoded = PackedChannels.decode(packed.bytes(), m.frameCount(), packed.decimals(),
                PackedChannels.rotationColumns(m.skeleton()));
        assertBitsEqual(computed.values(), decoded, "computed");
    }

    @Test
    void thePageHoldsEachClipsSkeletonChannelsAndLabelAndItsPositionsAreTheProjectsFk() throws IOException {
        Motion cmu = read(CMU);
        Motion lafan = read(LAFAN);
        ViewerPages page = page(List.of(clip("source", cmu), clip("other rig", lafan)), OPTIONS);
        JsonNode clips = page.data().get("clips");
        assertEquals(2, clips.size());
        List<Motion> motions = List.of(cmu, lafan);
        for (int i = 0; i < 2; i++) {
            JsonNode c = clips.get(i);
            Motion m = motions.get(i);
            Skeleton s = m.skeleton();
            assertEquals(i == 0 ? "source" : "other rig", c.get("label").asText());
            assertEquals(String.format("#%06x", StickFigureRenderer.panelRgb(i)), c.get("colour").asText());
            assertEquals(m.frameCount(), c.get("frames").asInt());
            assertEquals(m.frameTimeSeconds(), c.get("frameTime").asDouble());
            assertEquals(s.vertexCount(), c.get("names").size());
            for (int v = 0; v < s.vertexCount(); v++) {
                assertEquals(s.name(v), c.get("names").get(v).asText());
                assertEquals(s.parent(v), c.get("parents").get(v).asInt());
                assertEquals(s.isEndSite(v), c.get("endSites").get(v).asBoolean());
                for (int a = 0; a < 3; a++) {
                    assertEquals(s.offset(v, a), c.get("offsets").get(3 * v + a).asDouble());
                }
            }
            double[] decoded = page.values(i);
            assertBitsEqual(m.values(), decoded, c.get("file").asText());
            Motion back = Motion.ofOwned(s, m.frameTimeSeconds(), m.frameCount(), decoded);
            ForwardKinematics expected = new ForwardKinematics(s);
            ForwardKinematics actual = new ForwardKinematics(s);
            for (int t : new int[] {0, m.frameCount() / 2, m.frameCount() - 1}) {
                assertArrayEquals(expected.compute(m.frame(t)).positions(), actual.compute(back.frame(t)).positions());
            }
        }
        PanelMapping mapping = PanelMapping.of(cmu.skeleton(), lafan.skeleton());
        assertEquals(mapping.unit(), clips.get(1).get("unit").asDouble());
        assertTrue(mapping.unit() != 1, "another rig in other units is drawn at the first's size");
        for (int v = 0; v < cmu.skeleton().vertexCount(); v++) {
            assertEquals(mapping.standIn(v), clips.get(1).get("standIn").get(v).asInt());
            assertEquals(v, clips.get(0).get("standIn").get(v).asInt());
        }
    }

    @Test
    void thePageLoadsNothingFromElsewhereAndCarriesTheThreeJsLicence() throws IOException {
        ViewerPages page = page(List.of(clip("demo", BvhReader.read(DEMO).motion())), OPTIONS);
        String html = page.html();
        Matcher external = Pattern.compile("<(script|link|img|iframe|source)\\b[^>]*\\b(src|href)\\s*=",
                Pattern.CASE_INSENSITIVE).matcher(html);
        assertFalse(external.find(), () -> "refers to a resource: " + external.group());
        assertFalse(html.contains("@import"), "no CSS import");
        // the head's error collector, the data, one clip, three.js, the viewer
        assertEquals(5, count(html, "<script"));
        assertEquals(5, count(html, "</script>"));
        assertTrue(html.contains("<!-- three.js " + ViewerPage.threeVersion()), "names the bundled three.js");
        assertTrue(html.contains("Permission is hereby granted, free of charge"), "three.js' MIT licence");
        assertTrue(html.contains(ViewerPage.threeJs()), "three.js inlined whole");
        assertTrue(html.contains("<pre id=\"positions\""), "check mode's output element");
    }

    @Test
    void labelsAndFileNamesCannotBreakOutOfThePage() throws IOException {
        Motion m = BvhReader.read(DEMO).motion();
        String label = "a</script><script>alert(1)</script> & <!-- b";
        ViewerPages page = page(List.of(new ViewerPage.Clip("x</script>.bvh", label, m, ViewerPage.Feet.NONE)),
                OPTIONS);
        assertEquals(label, page.data().get("clips").get(0).get("label").asText());
        assertEquals("x</script>.bvh", page.data().get("clips").get(0).get("file").asText());
        assertEquals(5, count(page.html(), "</script>"));
        assertTrue(page.html().contains("<title>a&lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt; &amp; &lt;!-- b</title>"));
    }

    @Test
    void contactSegmentsAreThePairsRenderDrawsFrameByFrame() throws IOException {
        Motion demo = BvhReader.read(DEMO).motion();
        ViewerPages page = page(List.of(clip("demo", demo)), OPTIONS);
        List<int[]> segments = new ArrayList<>();
        for (JsonNode s : page.data().get("contacts")) {
            segments.add(new int[] {s.get(0).asInt(), s.get(1).asInt(), s.get(2).asInt(), s.get(3).asInt()});
        }
        assertFalse(segments.isEmpty(), "the demo's hands meet");
        List<ContactSpan> spans = Contacts.detect(demo, ContactOptions.defaults());
        int[] instance = Contacts.partInstances(demo.skeleton());
        ForwardKinematics fk = new ForwardKinematics(demo.skeleton());
        int framesWithContacts = 0;
        for (int t = 0; t < demo.frameCount(); t++) {
            List<int[]> expected = StickFigureRenderer.activePairs(spans, instance, fk.compute(demo.frame(t)).positions(), t);
            List<String> shown = new ArrayList<>();
            for (int[] s : segments) {
                if (s[2] <= t && t <= s[3]) {
                    shown.add(s[0] + "-" + s[1]);
                }
            }
            List<String> wanted = expected.stream().map(p -> p[0] + "-" + p[1]).sorted().toList();
            assertEquals(wanted, shown.stream().sorted().toList(), "frame " + t);
            framesWithContacts += expected.isEmpty() ? 0 : 1;
        }
        assertTrue(framesWithContacts > 100, "frames with contacts: " + framesWithContacts);
        assertEquals(String.format("#%06x", StickFigureRenderer.contactRgb()), page.data().get("contactColour").asText());
    }

    @Test
    void plantedFeetAreRunsOfTheFramesWeighingAtLeastOneHalf() throws IOException {
        Motion demo = BvhReader.read(DEMO).motion().frames(0, 6);
        // two feet over six frames, frame after frame: (foot 3, foot 7) at t = 0, 1, ..., 5
        double[] weights = {1, 0, 0.5, 0, 0.49, 0.2, 0, 1, 1, 1, 0.7, 1};
        ViewerPage.Feet feet = new ViewerPage.Feet(new int[] {3, 7}, weights);
        ViewerPages page = page(List.of(new ViewerPage.Clip("d.bvh", "d", demo, feet)), OPTIONS);
        JsonNode json = page.data().get("clips").get(0).get("feet");
        assertEquals(3, json.get(0).get("vertex").asInt());
        assertEquals("[0,1,4,5]", json.get(0).get("runs").toString());
        assertEquals(7, json.get(1).get("vertex").asInt());
        assertEquals("[3,5]", json.get(1).get("runs").toString());
    }

    @Test
    void aClipIsPlacedOnItsLowestPointAndItsMeanRootPosition() {
        Motion m = read(CMU);
        double[] placement = ViewerPage.placement(m, 1);
        double[] all = ForwardKinematics.positionsOfAllFrames(m);
        double lowest = Double.POSITIVE_INFINITY;
        double meanX = 0;
        for (int t = 0; t < m.frameCount(); t++) {
            meanX += all[t * 3 * m.skeleton().vertexCount()] / m.frameCount();
        }
        for (int i = 1; i < all.length; i += 3) {
            lowest = Math.min(lowest, all[i]);
        }
        assertEquals(lowest, placement[1], 1e-9, "floor: the lowest height reached (every frame sampled below 4000)");
        assertEquals(meanX, placement[0], 1e-9);
        assertTrue(placement[3] > 0.2 * m.skeleton().height(), "extent " + placement[3]);
    }

    private static int count(String text, String part) {
        int n = 0;
        for (int i = text.indexOf(part); i >= 0; i = text.indexOf(part, i + 1)) {
            n++;
        }
        return n;
    }

    /** Equal bit for bit, except that a −0 may come back as 0. */
    private static void assertBitsEqual(double[] expected, double[] actual, String what) {
        assertEquals(expected.length, actual.length, what);
        for (int i = 0; i < expected.length; i++) {
            boolean zeros = expected[i] == 0 && actual[i] == 0;
            if (!zeros && Double.doubleToLongBits(expected[i]) != Double.doubleToLongBits(actual[i])) {
                throw new AssertionError(what + ": value " + i + " decoded as " + actual[i] + ", was " + expected[i]);
            }
        }
    }
}
