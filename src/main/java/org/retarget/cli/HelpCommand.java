package org.retarget.cli;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.ArgGroupSpec;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.Parameters;

/**
 * {@code retarget help [TOPIC]}: the main help, a command's help, or {@code dgp}: the solver and
 * research options of {@code --method dgp} (hidden from the main help) under the headings of
 * {@link DgpOptions#HELP_GROUPS}.
 */
@Command(name = "help", header = "Shows the help of retarget, of a command, or of dgp's solver and research options.",
        mixinStandardHelpOptions = true, versionProvider = VersionProvider.class, usageHelpWidth = 100,
        description = "retarget help dgp lists the options of --method dgp that the main help leaves out, grouped;"
            + " retarget help COMMAND is retarget COMMAND --help.",
        footerHeading = "%nExamples:%n",
        footer = {"  retarget help dgp", "  retarget help render"})
public final class HelpCommand implements Callable<Integer> {
    @Parameters(paramLabel = "TOPIC", arity = "0..1", description = "dgp, or a command name. e.g. dgp")
    String topic;

    @CommandLine.Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        CommandLine root = spec.root().commandLine();
        PrintWriter out = spec.commandLine().getOut();
        if (topic == null) {
            root.usage(out);
        } else if (topic.equals("dgp")) {
            out.print(dgpHelp(root.getCommandSpec()));
        } else if (root.getSubcommands().containsKey(topic)) {
            root.getSubcommands().get(topic).usage(out);
        } else {
            throw new UserError(ExitCode.USAGE, "help: no topic '" + topic + "'; expected dgp or one of "
                    + String.join(", ", root.getSubcommands().keySet()));
        }
        out.flush();
        return ExitCode.OK.code();
    }

    /** The hidden options of {@code root} under their headings; any not in a group under "Other". */
    static String dgpHelp(CommandSpec root) {
        Map<String, List<OptionSpec>> groups = new LinkedHashMap<>();
        Set<OptionSpec> placed = new LinkedHashSet<>();
        for (Map.Entry<String, List<String>> g : DgpOptions.HELP_GROUPS.entrySet()) {
            List<OptionSpec> options = new ArrayList<>();
            for (String name : g.getValue()) {
                OptionSpec o = root.findOption(name);
                if (o != null) {
                    options.add(o);
                    placed.add(o);
                }
            }
            groups.put(g.getKey(), options);
        }
        List<OptionSpec> other = new ArrayList<>();
        for (OptionSpec o : root.options()) {
            if (o.hidden() && !placed.contains(o)) {
                other.add(o);
            }
        }
        if (!other.isEmpty()) {
            groups.put("Other", other);
        }
        CommandSpec sections = CommandSpec.create();
        sections.usageMessage().width(root.usageMessage().width()).sortOptions(false)
                .longOptionsMaxWidth(root.usageMessage().longOptionsMaxWidth());
        for (Map.Entry<String, List<OptionSpec>> g : groups.entrySet()) {
            if (g.getValue().isEmpty()) {
                continue;
            }
            ArgGroupSpec.Builder group = ArgGroupSpec.builder().heading("%n" + g.getKey() + ":%n").exclusive(false)
                    .validate(false);
            for (OptionSpec o : g.getValue()) {
                group.addArg(OptionSpec.builder(o).hidden(false).build());
            }
            sections.addArgGroup(group.build());
        }
        StringBuilder text = new StringBuilder();
        text.append(String.format("Solver and research options of --method dgp (main options: retarget --help;"
                + " defaults: docs/dgp.md)%n"));
        text.append(new CommandLine.Help(sections, CommandLine.Help.defaultColorScheme(CommandLine.Help.Ansi.OFF))
                .optionListGroupSections());
        text.append(String.format("%nExample:%n  retarget walk.bvh --scale shoulders=0.7 --paper --steps 5"
                + " --report paper.json -o walk_paper.bvh%n"));
        return text.toString();
    }
}
