package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The outputs the documents show verbatim are what the commands print: every fenced block of
 * README.md and docs/*.md whose first line is {@code $ scripts/retarget ...} is a transcript — each
 * {@code $} line is run (paths under {@code out/} in a temporary folder) and must print exactly the
 * lines that follow it, up to the next {@code $} line or the end of the block.
 */
class DocumentedOutputsTest {
    @TempDir
    Path dir;

    /** A command of a transcript and the lines it must print. */
    record Step(String document, String command, List<String> expected) {
    }

    static List<Path> documents() throws IOException {
        List<Path> docs = new ArrayList<>(List.of(Path.of("README.md")));
        try (Stream<Path> s = Files.list(Path.of("docs"))) {
            s.filter(p -> p.toString().endsWith(".md")).sorted().forEach(docs::add);
        }
        return docs;
    }

    /** The transcripts of {@code doc}, one list of steps per block, in order. */
    static List<List<Step>> transcripts(Path doc) throws IOException {
        List<List<Step>> blocks = new ArrayList<>();
        List<String> lines = Files.readAllLines(doc);
        for (int i = 0; i < lines.size(); i++) {
            if (!lines.get(i).startsWith("```") || i + 1 >= lines.size()
                    || !lines.get(i + 1).startsWith("$ scripts/retarget ")) {
                continue;
            }
            List<Step> steps = new ArrayList<>();
            int j = i + 1;
            while (!lines.get(j).startsWith("```")) {
                String command = lines.get(j).substring(2);
                List<String> expected = new ArrayList<>();
                for (j++; !lines.get(j).startsWith("```") && !lines.get(j).startsWith("$ "); j++) {
                    expected.add(lines.get(j));
                }
                steps.add(new Step(doc + ":" + (i + 1), command, expected));
            }
            blocks.add(steps);
            i = j;
        }
        return blocks;
    }

    /** The words of {@code command} after {@code scripts/retarget}, out/ paths in {@code dir}. */
    private List<String> arguments(String command) {
        List<String> args = new ArrayList<>();
        for (String w : command.trim().split("\\s+")) {
            args.add(w.startsWith("out/") ? dir.resolve(w.substring(4)).toString() : w);
        }
        return args.subList(1, args.size());
    }

    @Test
    void everyTranscriptInTheDocumentsIsWhatTheCommandsPrint() throws IOException {
        int checked = 0;
        for (Path doc : documents()) {
            for (List<Step> block : transcripts(doc)) {
                for (Step step : block) {
                    CommandRun run = CommandRun.of(arguments(step.command()).toArray(String[]::new));
                    assertEquals(0, run.exitCode(), step.document() + ": " + step.command() + "\n" + run.err());
                    String printed = run.out() + run.err();
                    List<String> lines = printed.isEmpty() ? List.of() : List.of(printed.split("\n", -1));
                    if (!lines.isEmpty() && lines.get(lines.size() - 1).isEmpty()) {
                        lines = lines.subList(0, lines.size() - 1);
                    }
                    assertEquals(String.join("\n", step.expected()), String.join("\n", lines),
                            step.document() + ": " + step.command());
                    checked++;
                }
            }
        }
        // docs/pictures.md's contacts table and the two runs that make its files
        assertTrue(checked >= 3, "transcripts found: " + checked);
    }

    @Test
    void theReadmesErrorExampleIsWhatTheCommandPrints() throws IOException {
        CommandRun run = CommandRun.of("testdata/demo_contact.bvh", "--decimals", "341", "-o",
                dir.resolve("x.bvh").toString());
        assertEquals(2, run.exitCode());
        String readme = String.join(" ", Files.readString(Path.of("README.md")).split("\\s+"));
        assertTrue(readme.contains("`" + run.err().strip() + "`"), "README shows: " + run.err().strip());
    }
}
