package org.retarget.bvh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * The hand-written malformed fixtures under {@code src/test/resources/bvh/malformed} (each a small
 * change of {@code bvh/valid.bvh}): the exact one-line message of each, as listed in
 * {@code docs/bad-input.md}.
 */
class BvhReaderMalformedTest {

    static Stream<Arguments> table() {
        return Stream.of(
                Arguments.of("empty.bvh", 1, "expected HIERARCHY, found the end of the file (the file is empty)"),
                Arguments.of("blank_lines_only.bvh", 3,
                        "expected HIERARCHY, found the end of the file (the file holds only blanks)"),
                Arguments.of("misspelled_hierarchy.bvh", 1, "expected HIERARCHY, found \"HIERARCHIE\""),
                Arguments.of("root_without_name.bvh", 2, "expected a joint name after ROOT, found \"{\""),
                Arguments.of("missing_close_brace.bvh", 15,
                        "expected JOINT, End Site or } in joint \"Hips\", found \"MOTION\""),
                Arguments.of("extra_close_brace.bvh", 16, "expected ROOT or MOTION after the hierarchy, found \"}\""),
                Arguments.of("truncated_in_hierarchy.bvh", 9,
                        "expected a channel count (0 to 6) after CHANNELS of \"Spine\", found the end of the file"),
                Arguments.of("missing_channels.bvh", 6, "expected CHANNELS of \"Hips\", found \"JOINT\""),
                Arguments.of("bad_channel_name.bvh", 9, "expected a channel name (Xposition, Yposition, Zposition, "
                        + "Xrotation, Yrotation, Zrotation) in CHANNELS of \"Spine\", found \"Xrot\""),
                Arguments.of("channel_twice.bvh", 9,
                        "expected each channel once in CHANNELS of \"Spine\", found Zrotation twice"),
                Arguments.of("channels_count_not_a_number.bvh", 9,
                        "expected a channel count (0 to 6) after CHANNELS of \"Spine\", found \"seven\""),
                Arguments.of("channels_count_too_big.bvh", 9,
                        "expected 3 channel names after CHANNELS 3 of \"Spine\", found 2"),
                Arguments.of("channels_count_too_small.bvh", 9,
                        "expected 2 channel names after CHANNELS 2 of \"Spine\", found 3"),
                Arguments.of("offset_two_numbers.bvh", 9,
                        "expected 3 numbers after OFFSET of \"Spine\", found 2 numbers and then \"CHANNELS\""),
                Arguments.of("offset_not_a_number.bvh", 12, "expected 3 numbers after OFFSET of the End Site of "
                        + "\"Spine\", found 1 number and then \"five\""),
                Arguments.of("end_without_site.bvh", 10, "expected Site after End in joint \"Spine\", found \"Effector\""),
                Arguments.of("end_site_with_channels.bvh", 13, "expected CHANNELS 0 in the End Site of \"Spine\" "
                        + "(an End Site has no channels), found \"3\""),
                Arguments.of("no_motion.bvh", 15, "expected ROOT or MOTION after the hierarchy, found the end of the file"),
                Arguments.of("frames_not_a_number.bvh", 17,
                        "expected a frame count (a whole number >= 0) after Frames:, found \"many\""),
                Arguments.of("frames_negative.bvh", 17,
                        "expected a frame count (a whole number >= 0) after Frames:, found \"-2\""),
                Arguments.of("no_frame_time.bvh", 18, "expected Frame Time: after Frames:, found \"0\""),
                Arguments.of("frame_time_zero.bvh", 18,
                        "expected a frame time in seconds (a number > 0) after Frame Time:, found \"0\""),
                Arguments.of("frame_time_infinity.bvh", 18,
                        "expected a frame time in seconds (a number > 0) after Frame Time:, found \"Infinity\""),
                Arguments.of("too_many_values.bvh", 20, "frame 2 has 10 values, expected 9 (sum of CHANNELS)"),
                Arguments.of("too_few_values.bvh", 20, "frame 2 has 8 values, expected 9 (sum of CHANNELS)"),
                Arguments.of("decimal_comma.bvh", 20, "frame 2, value 5: expected a finite decimal number, found \"2,5\""),
                Arguments.of("nan_value.bvh", 20, "frame 2, value 3: expected a finite decimal number, found \"NaN\""),
                Arguments.of("hex_value.bvh", 20, "frame 2, value 3: expected a finite decimal number, found \"0x1p3\""),
                Arguments.of("float_suffix.bvh", 20,
                        "frame 2, value 9: expected a finite decimal number, found \"1.0f\""),
                Arguments.of("overflowing_value.bvh", 20,
                        "frame 2, value 9: expected a finite decimal number, found \"1e999\""),
                Arguments.of("offset_too_large.bvh", 8, "expected OFFSET values of \"Spine\" within ±1e150 (distances"
                        + " square them), found 1e154"),
                Arguments.of("position_too_large.bvh", 20, "frame 2, value 2 (a position of Hips): expected a position"
                        + " within ±1e150 (distances square them), found \"-2e160\""));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("table")
    void failsWithTheDecidedMessage(String file, int line, String detail) {
        byte[] bytes = resource("/bvh/malformed/" + file);
        BvhFormatException e = assertThrows(BvhFormatException.class, () -> BvhReader.parse(file, bytes));
        assertEquals(file + ":" + line + ": " + detail, e.getMessage());
        assertEquals(line, e.line());
        assertEquals(detail, e.detail());
        assertEquals(file, e.source());
    }

    static byte[] resource(String name) {
        try (InputStream in = BvhReaderMalformedTest.class.getResourceAsStream(name)) {
            if (in == null) {
                throw new IllegalArgumentException("no test resource " + name);
            }
            return in.readAllBytes();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
