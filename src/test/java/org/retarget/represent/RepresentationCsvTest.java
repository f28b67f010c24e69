package org.retarget.represent;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.StringReader;
import java.io.StringWriter;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;

class RepresentationCsvTest {

    /** BVH → ρ′ CSV (default 9 decimals) → ρ′ → positions, against FK of the BVH. */
    @Test
    void theCsvAloneRebuildsThePositions() throws IOException {
        for (String file : List.of("cmu/01_02_25frames.bvh", "cmu/variants/131_01_max.bvh",
                "other/lo-th/avatarlab_walk_daz6ch.bvh", "other/sfu/eunhoj_roll_sfu_style.bvh")) {
            Motion m = SharedBvhData.motion(file);
            MixedRepresentation rep = MixedRepresentation.of(m, AncestorRule.SKIP_ZERO_LENGTH);
            StringWriter csv = new StringWriter();
            long rows = RepresentationCsv.withDecimals(9).write(rep, true, csv);
            MixedRepresentation back = RepresentationCsv.read(m.skeleton(), AncestorRule.SKIP_ZERO_LENGTH,
                    new StringReader(csv.toString()), file);
            assertEquals(m.frameCount(), back.frameCount());
            assertTrue(rows >= (long) m.frameCount() * m.skeleton().vertexCount());
            double[] expected = ForwardKinematics.positionsOfAllFrames(m);
            double[] actual = back.positions();
            double worst = 0;
            for (int i = 0; i < expected.length; i++) {
                worst = Math.max(worst, Math.abs(expected[i] - actual[i]));
            }
            assertTrue(worst <= 1e-9 * m.skeleton().height(), file + ": " + worst / m.skeleton().height());
        }
    }

    @Test
    void aRowOfTheWrongKindNamesTheLine() {
        Motion m = SharedBvhData.motion("cmu/01_02_25frames.bvh");
        String csv = RepresentationCsv.HEADER + "\n0,Hips,vector-torsion,1,2,\n";
        IOException e = assertThrows(IOException.class, () -> RepresentationCsv.read(m.skeleton(),
                AncestorRule.SKIP_ZERO_LENGTH, new StringReader(csv), "x.csv"));
        assertEquals("x.csv:2: Hips is in R under the ancestor rule skip-zero-length, so its rows are euler, found"
                + " vector-torsion", e.getMessage());
        IOException missing = assertThrows(IOException.class, () -> RepresentationCsv.read(m.skeleton(),
                AncestorRule.SKIP_ZERO_LENGTH, new StringReader(RepresentationCsv.HEADER + "\n0,Hips,euler,1,2,3\n"),
                "y.csv"));
        assertEquals("y.csv: frame 0 has no row for LHipJoint", missing.getMessage());
    }

    @Test
    void quotedNamesSplitRight() {
        assertEquals(List.of("0", "a,\"b", "euler", "1", "", ""), RepresentationCsv.fields("0,\"a,\"\"b\",euler,1,,"));
        String name = "a,\"b";
        assertEquals(List.of("0", name), RepresentationCsv.fields("0," + org.retarget.files.CsvFields.quote(name)));
    }
}
