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
}
