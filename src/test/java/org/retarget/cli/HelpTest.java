package org.retarget.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;
import picocli.CommandLine.Model.OptionSpec;

/** Every help fits a screen, and every option is documented in one of them. */
class HelpTest {
    private static final int SCREEN = 60;

    private static int lines(String text) {
        return text.split("\n", -1).length - (text.endsWith("\n") ? 1 : 0);
    }

    /** Whether {@code help} shows {@code o}: its name, or {@code --[no-]name} when negatable. */
    private static boolean shows(String help, OptionSpec o) {
        for (String name : o.names()) {
            if (help.contains(name + " ") || help.contains(name + "=") || help.contains(name + "\n")
                    || (o.negatable() && help.contains("--[no-]" + name.substring(2)))) {
                return true;
            }
        }
        return false;
    }

    @Test
    void theMainHelpAndDgpsFitAScreenAndTogetherDocumentEveryOption() {
        CommandRun main = CommandRun.of("--help");
        CommandRun dgp = CommandRun.of("help", "dgp");
        assertEquals(0, main.exitCode());
        assertEquals(0, dgp.exitCode());
        assertTrue(lines(main.out()) <= SCREEN, lines(main.out()) + " lines:\n" + main.out());
        assertTrue(lines(dgp.out()) <= SCREEN, lines(dgp.out()) + " lines:\n" + dgp.out());
        List<String> undocumented = new ArrayList<>();
        List<String> both = new ArrayList<>();
        for (OptionSpec o : RetargetCommand.commandLine().getCommandSpec().options()) {
            boolean inMain = shows(main.out(), o);
            boolean inDgp = shows(dgp.out(), o);
            if (!inMain && !inDgp) {
                undocumented.add(o.longestName());
            }
            if (inMain && inDgp && !o.hidden()) {
                both.add(o.longestName());
            }
            // what the main help leaves out is exactly what dgp's help lists
            assertEquals(o.hidden(), inDgp && !inMain, o.longestName());
        }
        assertEquals(List.of(), undocumented);
        assertTrue(main.out().contains("retarget help dgp"), "the main help points to the dgp help");
        // headings, and a group for every hidden option
        for (String heading : DgpOptions.HELP_GROUPS.keySet()) {
            assertTrue(dgp.out().contains("\n" + heading + ":\n"), heading);
        }
        assertTrue(!dgp.out().contains("\nOther:\n"), "every dgp option has a heading:\n" + dgp.out());
    }

    @Test
    void everyCommandsHelpFitsAScreenAndListsEveryOption() {
        CommandLine top = RetargetCommand.commandLine();
        for (CommandLine sub : top.getSubcommands().values()) {
            String name = sub.getCommandName();
            CommandRun run = CommandRun.of(name, "--help");
            assertEquals(0, run.exitCode(), name);
            assertTrue(lines(run.out()) <= SCREEN, name + ": " + lines(run.out()) + " lines:\n" + run.out());
            for (OptionSpec o : sub.getCommandSpec().options()) {
                assertTrue(shows(run.out(), o), name + " " + o.longestName() + ":\n" + run.out());
            }
            assertEquals(run.out(), CommandRun.of("help", name).out(), "retarget help " + name);
            // the command list shows one line per command
            assertTrue(sub.getCommandSpec().usageMessage().header().length == 1, name + " has a one-line header");
        }
    }

    @Test
    void anUnknownTopicIsAUsageError() {
        CommandRun run = CommandRun.of("help", "solver");
        assertEquals(2, run.exitCode());
        assertTrue(run.err().startsWith("retarget: help: no topic 'solver'; expected dgp or one of map, "), run.err());
    }
}
