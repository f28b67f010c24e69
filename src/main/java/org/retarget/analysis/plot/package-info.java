/** Pictures: heat maps, stick-figure renders and animated previews; the only place with AWT and charts. */
package org.retarget.analysis.plot;
