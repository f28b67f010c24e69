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
 * @param factor the length factor, finite and {@code > 0}
 */
public record MorphologySpec(String name, double factor) {

    public MorphologySpec {
        if (name.isEmpty()) {
            throw new MorphologyException("a scale needs a name before '=', e.g. shoulders=0.7");
        }
        if (!(factor > 0) || Double.isInfinite(factor)) {
            throw new MorphologyException("the factor of " + name + " must be a finite number > 0, was " + factor);
        }
    }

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
        if (!(factor > 0) || Double.isInfinite(factor)) {
            throw new MorphologyException("the factor in \"" + text + "\" must be a finite number > 0, was \""
                    + number + "\"");
        }
        return new MorphologySpec(name, factor);
    }

    @Override
    public String toString() {
        return name + "=" + String.format(Locale.ROOT, "%s", factor);
    }
}
