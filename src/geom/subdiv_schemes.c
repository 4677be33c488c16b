/* subdiv_schemes.c — the table of subdivision schemes (subdiv.h): one line per scheme, whose
 * entry its own file defines. An index is a scheme's number in mesh_subdivide; a scheme left
 * out of the build is a link error here, not a scheme quietly missing. */
#include "geom/subdiv.h"

extern const SubdivScheme subdiv_scheme_doo_sabin;       /* doosabin.c */
extern const SubdivScheme subdiv_scheme_catmull_clark;   /* catmull_clark.c */

const SubdivScheme *const subdiv_schemes[] = {
    [SUBDIV_DOO_SABIN] = &subdiv_scheme_doo_sabin,
    [SUBDIV_CATMULL_CLARK] = &subdiv_scheme_catmull_clark,
};

const int subdiv_nschemes = (int)(sizeof subdiv_schemes / sizeof subdiv_schemes[0]);
