package org.retarget.bvh;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.charset.StandardCharsets;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/** The number scanner against {@link Double#parseDouble}: same double, right places, right end. */
class BvhNumbersTest {

    @Provide
    Arbitrary<String> decimals() {
        Arbitrary<String> digits = Arbitraries.strings().withCharRange('0', '9').ofMinLength(0).ofMaxLength(24);
        Arbitrary<String> sign = Arbitraries.of("", "-", "+");
        Arbitrary<String> exponent = Arbitraries.oneOf(Arbitraries.just(""),
                Combinators.combine(Arbitraries.of("e", "E"), Arbitraries.of("", "-", "+"),
                        Arbitraries.integers().between(0, 330)).as((e, s, n) -> e + s + n));
        return Combinators.combine(sign, digits, Arbitraries.of(true, false), digits, exponent)
                .as((s, a, point, b, e) -> s + a + (point ? "." + b : "") + e)
                .filter(t -> !t.matches("[-+]?\\.?([eE].*)?"));
    }

    @Property(tries = 3000)
    void matchesParseDouble(@ForAll("decimals") String text, @ForAll("trailers") String trailer) {
        String mantissaPart = text.split("[eE]")[0];
        boolean hasDigitsBeforeExponent = mantissaPart.replaceAll("[^0-9]", "").length() > 0;
        byte[] bytes = (text + trailer).getBytes(StandardCharsets.ISO_8859_1);
        BvhNumbers numbers = new BvhNumbers();
        double v = numbers.parseToken(bytes, 0, bytes.length);
        if (!hasDigitsBeforeExponent) {
            assertEquals(Double.NaN, v);
            return;
        }
        assertEquals(Double.parseDouble(text), v, text);
        assertEquals(text.length(), numbers.end(), text);
        int point = mantissaPart.indexOf('.');
        int after = point < 0 ? 0 : mantissaPart.length() - point - 1;
        int exponent = text.length() > mantissaPart.length() ? Integer.parseInt(text.substring(mantissaPart.length() + 1)
                .replace("+", "")) : 0;
        assertEquals(Math.max(0, after - exponent), numbers.places(), text);
        assertEquals(v, numbers.parse(text.getBytes(StandardCharsets.ISO_8859_1), 0, text.length()), text);
    }

    @Provide
    Arbitrary<String> trailers() {
        return Arbitraries.of("", " ", "\t1", "\n", "\r\n", " 12345678901234567890", "\u0000");
    }

    @Property(tries = 1000)
    void rejectsTokensWithJunk(@ForAll("decimals") String text, @ForAll("junk") String junk) {
        byte[] bytes = (text + junk + " 1").getBytes(StandardCharsets.ISO_8859_1);
        BvhNumbers numbers = new BvhNumbers();
        assertEquals(Double.NaN, numbers.parseToken(bytes, 0, bytes.length), text + junk);
        assertEquals(text.length() + junk.length(), numbers.end());
    }

    @Provide
    Arbitrary<String> junk() {
        return Arbitraries.of("x", "..", "e", "f", "d", ",5", "-", "+", "e+", "E-", "%", "\u00e9", "1.2.3", "e5e");
    }
}
