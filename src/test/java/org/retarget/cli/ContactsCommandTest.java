package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ContactsCommandTest {
    static final String DEMO = "testdata/demo_contact.bvh";

    @TempDir
    Path dir;

    @Test
    void listsTheDemoContactsAndTheirDistancesAfterTransfer() {
        Path transfer = dir.resolve("transfer.bvh");
        CommandRun made = CommandRun.of(DEMO, "--method", "transfer", "--scale", "LeftShoulder=0.7", "--scale",
                "RightShoulder=0.7", "-o", transfer.toString(), "-q");
        assertEquals(0, made.exitCode(), made.err());
        CommandRun run = CommandRun.of("contacts", DEMO, transfer.toString(), "--threshold", "0.02");
        assertEquals(0, run.exitCode(), run.err());
        String out = run.out();
        assertTrue(out.startsWith(DEMO + ": 4 contact episodes closer than 0.02 x height (0.5900), "), out);
        assertTrue(out.matches("(?s).*\nLeftHand\u2013RightHand +134-296  0\\.240 / 0\\.322 \\(1\\.09%\\) +"
                + "1\\.289 / 1\\.675 \\(5\\.68%\\)\n.*"), out);
        assertTrue(out.matches("(?s).*\nHead_End\u2013LeftHandIndex1_End +367-472  0\\.250 / 0\\.319 .*"), out);
        CommandRun all = CommandRun.of("contacts", DEMO, "--threshold", "0.02", "--all-pairs");
        assertTrue(all.out().startsWith(DEMO + ": 35 contact spans"), all.out());
    }

    @Test
    void withoutContactsItSaysSoAndSuggestsAThreshold() throws java.io.IOException {
        Path small = Fixtures.write(dir, "small.bvh", Fixtures.SMALL);
        CommandRun run = CommandRun.of("contacts", small.toString(), "--threshold", "0.01");
        assertEquals(0, run.exitCode(), run.err());
        assertTrue(run.out().endsWith("\nno pair of hand, head, knee or foot vertices (>= 4 bones apart) comes that"
                + " close; try a larger --threshold, e.g. --threshold 0.02\n"), run.out());
        assertEquals(run, CommandRun.of("contacts", small.toString(), "--contact-threshold", "0.01"));
    }

    @Test
    void otherSkeletonsAreRefused() throws java.io.IOException {
        Path small = Fixtures.write(dir, "small.bvh", Fixtures.SMALL);
        CommandRun run = CommandRun.of("contacts", DEMO, small.toString());
        assertEquals(2, run.exitCode());
        assertTrue(run.err().contains("its joints differ"), run.err());
    }

    @Test
    void columnsAreLabelledByLabelsOrByFolderWhereNamesRepeat() throws java.io.IOException {
        Path a = java.nio.file.Files.createDirectories(dir.resolve("transfer")).resolve("demo.bvh");
        Path b = java.nio.file.Files.createDirectories(dir.resolve("dgp")).resolve("demo.bvh");
        java.nio.file.Files.copy(Path.of(DEMO), a);
        java.nio.file.Files.copy(Path.of(DEMO), b);
        String header = CommandRun.of("contacts", a.toString(), b.toString(), "--threshold", "0.02").out()
                .lines().toList().get(1);
        assertTrue(header.matches("pair +frames +transfer/demo\\.bvh +dgp/demo\\.bvh"), header);
        CommandRun labelled = CommandRun.of("contacts", a.toString(), b.toString(), "--threshold", "0.02", "--labels",
                "source,retargeted");
        assertTrue(labelled.out().lines().toList().get(1).matches("pair +frames +source +retargeted"), labelled.out());
        assertEquals(new CommandRun(2, "", "retarget: --labels gives 1 names for 2 files; give one per IN,"
                + " comma-separated\n"), CommandRun.of("contacts", a.toString(), b.toString(), "--labels", "x"));
    }

    @Test
    void measuringAllSpansAtOnceEqualsMeasuringEach() {
        org.retarget.skeleton.Motion demo = org.retarget.bvh.BvhReader.read(Path.of(DEMO)).motion();
        java.util.List<org.retarget.analysis.ContactSpan> spans = org.retarget.analysis.Contacts.detect(demo,
                org.retarget.analysis.ContactOptions.defaults().withThresholdFraction(0.02));
        java.util.List<org.retarget.analysis.PairDistance> all = org.retarget.analysis.Contacts.measure(spans, demo);
        for (int i = 0; i < spans.size(); i++) {
            assertEquals(org.retarget.analysis.Contacts.measure(spans.get(i), demo), all.get(i));
        }
    }
}
