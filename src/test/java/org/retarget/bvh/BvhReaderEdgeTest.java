package org.retarget.bvh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Skeleton;

/**
 * Every file under {@code ../shared/data/bvh/edge} has a designed outcome (the table of
 * {@code docs/bad-input.md}): an exact one-line error, or the rows read and the exact warnings.
 */
class BvhReaderEdgeTest {

    /** What reading one edge file must give. */
    private record Outcome(String error, int rows, List<String> warnings) {
        static Outcome fails(String message) {
            return new Outcome(message, -1, List.of());
        }

        static Outcome reads(int rows, String... warnings) {
            return new Outcome(null, rows, List.of(warnings));
        }
    }

    /** The decided outcomes; {@code %s} stands for the file as named in messages. */
    private static final Map<String, Outcome> TABLE = new LinkedHashMap<>();

    static {
        TABLE.put("channel_count/bvhio_test_root3channels.bvh", Outcome.reads(194));
        TABLE.put("channel_count/kevinxie_sample_del_1_joint2channels.bvh", Outcome.reads(2));
        TABLE.put("channel_count/kevinxie_sample_del_2_root4channels.bvh", Outcome.reads(2));
        TABLE.put("channel_order/pybvh_rotation_first_root.bvh", Outcome.reads(4));
        TABLE.put("frame_count_mismatch/avatarlab_pose1_declares1_has2rows.bvh", Outcome.reads(2,
                "%s:130: expected 1 row (Frames: 1), found 2; the 2 rows found are used"));
        TABLE.put("frame_count_mismatch/puppy_walk_fast_declares91_has93.bvh", Outcome.reads(93,
                "%s:120: expected 91 rows (Frames: 91), found 93; the 93 rows found are used"));
        TABLE.put("frame_time/bartekkpl_simple_1frame_frametime1.bvh", Outcome.reads(1));
        TABLE.put("frame_time/beeveeh_rotate_hip_frametime_1.8333.bvh", Outcome.reads(15));
        TABLE.put("frame_time/pybvh_full_precision_frame_time.bvh", Outcome.reads(3));
        TABLE.put("line_endings/dme_example_mixed_CRLF_LF.bvh", Outcome.reads(278));
        TABLE.put("malformed/alinen_tpose_JOINT_root_and_JOINT_Site_CHANNELS0.bvh", Outcome.reads(1,
                "%s:2: expected ROOT, found \"JOINT\"; read as ROOT",
                "%s:66: expected unique joint names, found \"Site\" 13 times (first at line 30); kept, a name "
                        + "selects the first of them"));
        TABLE.put("malformed/bvhio_a_motion_rows_only.bvh", Outcome.fails("%s:1: expected HIERARCHY, found \"0\""));
        TABLE.put("malformed/woosubwon_Coda02_short_rows.bvh",
                Outcome.fails("%s:327: frame 190 has 65 values, expected 66 (sum of CHANNELS)"));
        TABLE.put("multi_root/zzn_ChineseWestern_two_HIERARCHY_blocks.bvh", Outcome.fails(
                "%s:147: expected MOTION, found a second \"HIERARCHY\" (one skeleton per file is supported)"));
        TABLE.put("no_motion/raz_anim_no_motion_section.bvh",
                Outcome.fails("%s:38: expected ROOT or MOTION after the hierarchy, found the end of the file"));
        TABLE.put("one_frame/avatarlab_pose_cross_1frame.bvh", Outcome.reads(1));
        TABLE.put("one_frame/dme_rest_1frame.bvh", Outcome.reads(1));
        TABLE.put("one_frame/pybvh_standard_skeleton_1frame.bvh", Outcome.reads(1));
        TABLE.put("one_frame/webrtcgame_truebones_TPOSE_1frame.bvh", Outcome.reads(1));
        TABLE.put("synthetic/fairmotion_sinusoidal.bvh", Outcome.reads(120));
        TABLE.put("tiny/beeveeh_rotate_hip_15frames.bvh", Outcome.reads(15));
        TABLE.put("tiny/takumiasaki_debug_axes_3frames.bvh", Outcome.reads(3));
        TABLE.put("tricky_names/bvh_anim_test_simple_joint_named_End.bvh", Outcome.reads(2));
        TABLE.put("tricky_names/edinm_example3_joints_named_x_y.bvh", Outcome.reads(2));
        TABLE.put("truncated/bvhio_bar_declares3066_no_rows.bvh", Outcome.reads(0,
                "%s:133: expected 3066 rows (Frames: 3066), found 0; the 0 rows found are used"));
        TABLE.put("two_frames/mh_debug_2frames.bvh", Outcome.reads(2));
        TABLE.put("two_frames/mh_example1_2frames.bvh", Outcome.reads(2));
    }

    static Stream<Path> edgeFiles() {
        return SharedBvhData.parameters("edge");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("edgeFiles")
    void hasItsDesignedOutcome(Path file) {
        SharedBvhData.assumePresent();
        String key = SharedBvhData.ROOT.resolve("edge").relativize(file).toString().replace('\\', '/');
        Outcome expected = TABLE.get(key);
        assertTrue(expected != null, "no decided outcome for edge/" + key + "; add it to the table and docs/bad-input.md");
        String name = file.toString();
        if (expected.error() != null) {
            BvhFormatException e = assertThrows(BvhFormatException.class, () -> BvhReader.read(file));
            assertEquals(String.format(expected.error(), name), e.getMessage());
            assertFalse(e.getMessage().contains("\n"));
        } else {
            BvhFile read = BvhReader.read(file);
            assertEquals(expected.rows(), read.motion().frameCount());
            assertEquals(expected.warnings().stream().map(w -> String.format(w, name)).toList(), read.warnings());
        }
    }

    @Test
    void everyTableEntryIsAFile() {
        for (String key : TABLE.keySet()) {
            assertTrue(java.nio.file.Files.isRegularFile(SharedBvhData.file("edge/" + key)), key);
        }
    }

    @Test
    void topLevelJointAndJointSiteAreKept() {
        Skeleton s = BvhReader.read(SharedBvhData.file(
                "edge/malformed/alinen_tpose_JOINT_root_and_JOINT_Site_CHANNELS0.bvh")).motion().skeleton();
        assertEquals(-1, s.parent(0));
        assertEquals("Beta:Hips", s.name(0));
        int site = s.indexOf("Site");
        assertFalse(s.isEndSite(site), "JOINT Site stays a joint");
        assertEquals(0, s.channelCount(site));
        assertEquals("Beta:Head", s.name(s.parent(site)));
        assertEquals(23.0297, s.offset(site, 1));
    }

    @Test
    void aJointNamedEndIsAJoint() {
        Skeleton s = BvhReader.read(SharedBvhData.file("edge/tricky_names/bvh_anim_test_simple_joint_named_End.bvh"))
                .motion().skeleton();
        int end = s.indexOf("End");
        assertFalse(s.isEndSite(end));
        assertEquals(List.of(Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION), s.channels(end));
        assertEquals(1, s.childCount(end));
        assertTrue(s.isEndSite(s.child(end, 0)));
        assertEquals(30.0, s.offset(s.child(end, 0), 2));
    }

    @Test
    void rootWithRotationsBeforePositions() {
        BvhFile f = BvhReader.read(SharedBvhData.file("edge/channel_order/pybvh_rotation_first_root.bvh"));
        assertEquals(List.of(Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION, Channel.X_POSITION,
                Channel.Y_POSITION, Channel.Z_POSITION), f.motion().skeleton().channels(0));
    }

    @Test
    void rootWithThreeOrFourChannels() {
        Skeleton three = BvhReader.read(SharedBvhData.file("edge/channel_count/bvhio_test_root3channels.bvh"))
                .motion().skeleton();
        assertEquals(List.of(Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION), three.channels(0));
        Skeleton four = BvhReader.read(SharedBvhData.file("edge/channel_count/kevinxie_sample_del_2_root4channels.bvh"))
                .motion().skeleton();
        assertEquals(List.of(Channel.X_POSITION, Channel.Y_POSITION, Channel.X_ROTATION, Channel.Y_ROTATION),
                four.channels(0));
    }

    @Test
    void longFrameTimesAreKeptExactly() {
        assertEquals(0.0417083750417, BvhReader.read(SharedBvhData.file(
                "edge/frame_time/pybvh_full_precision_frame_time.bvh")).motion().frameTimeSeconds());
        assertEquals(0.016666666666666666, BvhReader.read(SharedBvhData.file(
                "edge/synthetic/fairmotion_sinusoidal.bvh")).motion().frameTimeSeconds());
        assertEquals(0.03333333333333333, BvhReader.read(SharedBvhData.file(
                "edge/channel_count/bvhio_test_root3channels.bvh")).motion().frameTimeSeconds());
    }
}
