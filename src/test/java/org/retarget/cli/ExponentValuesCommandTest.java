package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.retarget.bvh.BvhFile;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.BvhWriter;
import org.retarget.bvh.SharedBvhData;

/**
 * One value written with an exponent in a real clip: unchanged values come out byte-identical (the
 * exponent one included) and changed ones keep the file's usual places.
 */
class ExponentValuesCommandTest {
    @TempDir
    Path dir;

    /** CMU 01_02 in its shortest plain text, with frame 3's 7th value (a zero) written {@code 1.5e-20}. */
    private Path clipWithOneExponent() throws IOException {
        BvhFile cmu = BvhReader.read(SharedBvhData.file("cmu/01_02_25frames.bvh"));
        StringWriter text = new StringWriter();
        BvhWriter.withDecimals(cmu.valueDecimals()).write(cmu.motion(), text);
        List<String> lines = new java.util.ArrayList<>(text.toString().lines().toList());
        int row = lines.indexOf("MOTION") + 3 + 2;
        String[] values = lines.get(row).split(" ");
        assertEquals("0", values[6]);
        values[6] = "1.5e-20";
        lines.set(row, String.join(" ", values));
        return Files.writeString(dir.resolve("in.bvh"), String.join("\n", lines) + "\n");
    }

    private static List<String[]> rows(Path file) throws IOException {
        List<String> lines = Files.readAllLines(file);
        return lines.subList(lines.indexOf("MOTION") + 3, lines.size()).stream().map(l -> l.split(" ")).toList();
    }

    @Test
    void unchangedValuesComeOutByteIdenticalAndChangedOnesKeepTheFilesPlaces() throws IOException {
        Path in = clipWithOneExponent();
        BvhFile read = BvhReader.read(in);
        assertEquals(4, read.plainDecimals());
        assertEquals(21, read.valueDecimals());
        for (String scale : new String[] {"arms=1", "arms=1.2"}) {
            Path out = dir.resolve("out.bvh");
            CommandRun run = CommandRun.of(in.toString(), "--scale", scale, "-o", out.toString(), "-q");
            assertEquals(0, run.exitCode(), run.err());
            double[] before = read.motion().values();
            double[] after = BvhReader.read(out).motion().values();
            List<String[]> a = rows(in);
            List<String[]> b = rows(out);
            int columns = a.get(0).length;
            int unchanged = 0;
            int changed = 0;
            for (int t = 0; t < a.size(); t++) {
                for (int c = 0; c < columns; c++) {
                    if (Double.doubleToRawLongBits(before[t * columns + c]) == Double.doubleToRawLongBits(after[t * columns + c])) {
                        assertEquals(a.get(t)[c], b.get(t)[c], scale + ": frame " + (t + 1) + " column " + (c + 1));
                        unchanged++;
                    } else {
                        String v = b.get(t)[c];
                        assertTrue(!v.contains("e") && (v.indexOf('.') < 0 || v.length() - v.indexOf('.') - 1 <= 6),
                                scale + ": frame " + (t + 1) + " column " + (c + 1) + ": " + v);
                        changed++;
                    }
                }
            }
            assertTrue(unchanged > 0, scale);
            if (scale.equals("arms=1")) {
                assertEquals("1.5e-20", b.get(2)[6], "the exponent value is unchanged by arms=1");
            } else {
                assertTrue(changed > 0, "the edit changes values");
            }
        }
    }
}
