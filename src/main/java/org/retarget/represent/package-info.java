/**
 * The mixed Euler / vector–torsion representation ρ′ of Section III: bond and torsion angles from
 * positions, NeRF reconstruction, and degree-of-freedom counts.
 */
package org.retarget.represent;
