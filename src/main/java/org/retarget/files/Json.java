package org.retarget.files;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;

/** The JSON mapper of every file the program writes. */
public final class Json {
    private Json() {
    }

    /**
     * A mapper that leaves the stream or writer it writes to open ({@link AtomicFile} closes it, then
     * moves the file into place) and does not flush after every value.
     */
    public static ObjectMapper mapper() {
        ObjectMapper mapper = new ObjectMapper().disable(SerializationFeature.FLUSH_AFTER_WRITE_VALUE);
        mapper.getFactory().disable(JsonGenerator.Feature.AUTO_CLOSE_TARGET);
        return mapper;
    }
}
