package org.retarget.skeleton;

import java.util.Locale;

/**
 * One morphology edit, {@code NAME=FACTOR}: multiply the lengths of the bones named by {@code name}
 * by {@code factor}. {@code name} is a joint name (the bones <em>starting</em> at that joint, i.e. the
 * offsets of its children), a glob over joint names ({@code Left*}, {@code ?}, {@code [..]}), or a bone
 * group of {@link BoneGroups} ({@code shoulders}, {@code forearms}, …). The prefixes {@code joint:} and
 * {@code group:} force one reading when a name is both.
 *
 * @param name   what to scale, as written by the user
 * @param factor the length factor, from {@link #MIN_FACTOR} to {@link #MAX_FACTOR}
 */
public record MorphologySpec(String name, double factor) {

    public MorphologySpec {
        if (name.isEmpty()) {
            throw new MorphologyException("a scale needs a name before '=', e.g. shoulders=0.7");
        }
        if (!(factor >= MIN_FACTOR && factor <= MAX_FACTOR)) {
            throw new MorphologyException("the factor of " + name + " must be a number from 1e-6 to 1e6, was " + factor);
        }
    }

    /** The range of a factor: bone lengths change by at most six orders of magnitude per edit. */
    public static final double MIN_FACTOR = 1e-6;
    public static final double MAX_FACTOR = 1e6;

    /**
     * Parses {@code NAME=FACTOR}; the factor is split at the last {@code '='} and read with
     * {@link Double#parseDouble} (so {@code 0.7}, {@code 7e-1}).
     */
    public static MorphologySpec parse(String text) {
        int eq = text.lastIndexOf('=');
        if (eq < 0) {
            throw new MorphologyException("expected NAME=FACTOR (e.g. shoulders=0.7), was \"" + text + "\"");
        }
        String name = text.substring(0, eq).trim();
        String number = text.substring(eq + 1).trim();
        double factor;
        try {
            factor = Double.parseDouble(number);
        } catch (NumberFormatException e) {
            throw new MorphologyException("the factor in \"" + text + "\" must be a finite number > 0, was \""
                    + number + "\"");
        }
        if (!(factor >= MIN_FACTOR && factor <= MAX_FACTOR)) {
            throw new MorphologyException("the factor in \"" + text + "\" must be a number from 1e-6 to 1e6, was \"" + number + "\"");
        }
        return new MorphologySpec(name, factor);
    }

    @Override
    public String toString() {
        return name + "=" + String.format(Locale.ROOT, "%s", factor);
    }
}
