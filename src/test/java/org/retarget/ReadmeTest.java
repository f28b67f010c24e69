package org.retarget;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.retarget.cli.ExitCode;

/** What the README promises about the build, the tests and the exit codes, checked against the code. */
class ReadmeTest {
    private static final Path README = Path.of("README.md");

    @Test
    void theExitCodeTableIsExitCode() throws IOException {
        List<String> table = new ArrayList<>();
        Matcher m = Pattern.compile("(?m)^\\| (\\d) \\| (.+) \\|$").matcher(Files.readString(README));
        while (m.find()) {
            table.add(m.group(1) + " " + m.group(2).replace("`", ""));
        }
        List<String> codes = new ArrayList<>();
        for (ExitCode c : ExitCode.values()) {
            codes.add(c.code() + " " + c.meaning());
        }
        assertEquals(codes, table);
    }

    @Test
    void theFirstTwoCommandsAreBuildWithDemoThenTheTestsAndCiRunsThatTestCommand() throws IOException {
        String readme = Files.readString(README);
        int section = readme.indexOf("## First two commands on a fresh machine");
        assertTrue(section >= 0, "section missing");
        int start = readme.indexOf("```sh\n", section) + "```sh\n".length();
        List<String> commands = readme.substring(start, readme.indexOf("```", start)).lines().toList();
        assertEquals(2, commands.size(), commands.toString());
        assertTrue(commands.get(0).startsWith("mvn -q package -DskipTests && scripts/retarget testdata/"),
                commands.get(0));
        String testCommand = commands.get(1);
        assertEquals("mvn -q test", testCommand);
        List<String> ci = Files.readAllLines(Path.of(".ci/run")).stream().filter(l -> !l.isBlank()).toList();
        // .ci/run runs exactly that command (one mvn line), then prints Surefire's count of tests run
        assertEquals(List.of(testCommand), ci.stream().filter(l -> l.startsWith("mvn ")).toList());
        assertTrue(ci.stream().anyMatch(l -> l.contains("Tests run: %d, Failures: %d, Errors: %d, Skipped: %d")),
                "prints the test count");
        String[] words = commands.get(0).split(" ");
        assertTrue(Files.isExecutable(Path.of(words[5])), words[5]);
        assertTrue(Files.isRegularFile(Path.of(words[6])), words[6]);
    }
}
