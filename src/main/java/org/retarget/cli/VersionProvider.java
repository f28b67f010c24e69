package org.retarget.cli;

import picocli.CommandLine.IVersionProvider;

/** The version from the jar manifest, or "development" when run from classes. */
final class VersionProvider implements IVersionProvider {
    @Override
    public String[] getVersion() {
        String v = RetargetCommand.class.getPackage().getImplementationVersion();
        return new String[] {"retarget " + (v == null ? "development build" : v)};
    }
}
