/* test_fmtfloat — ~F ~E ~G digits and layout against the text SBCL prints for the same
 * directive and double (cases drawn from a sweep of random doubles over the whole range). */
#include "check.h"
#include "lisp/fmtfloat.h"

#include <stdlib.h>

typedef struct {
    const char *name;
    char kind;
    int w, d, e, k, at, ovf, pad;
    double x;
    const char *expected;
} Case;

static const Case cases[] = {
    { "~F 3.2", 'F', FMT_NONE, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 3.2, "3.2" },
    { "~F 2.4375", 'F', FMT_NONE, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 2.4375, "2.4375" },
    { "~F 77.535", 'F', FMT_NONE, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 77.535, "77.535" },
    { "~F 9.810101810910728e14", 'F', FMT_NONE, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 9.810101810910728e14, "981010181091072.8" },
    { "~,3F 235.75", 'F', FMT_NONE, 3, FMT_NONE, FMT_NONE, 0, -1, 32, 235.75, "235.750" },
    { "~,3F 7.909090909090909", 'F', FMT_NONE, 3, FMT_NONE, FMT_NONE, 0, -1, 32, 7.909090909090909, "7.909" },
    { "~,3F 139.0", 'F', FMT_NONE, 3, FMT_NONE, FMT_NONE, 0, -1, 32, 139.0, "139.000" },
    { "~,3F 4.777777777777778", 'F', FMT_NONE, 3, FMT_NONE, FMT_NONE, 0, -1, 32, 4.777777777777778, "4.778" },
    { "~,0F 6167.892739041929", 'F', FMT_NONE, 0, FMT_NONE, FMT_NONE, 0, -1, 32, 6167.892739041929, "6168." },
    { "~,0F 73.0", 'F', FMT_NONE, 0, FMT_NONE, FMT_NONE, 0, -1, 32, 73.0, "73." },
    { "~,0F -3.822647662219843e-32", 'F', FMT_NONE, 0, FMT_NONE, FMT_NONE, 0, -1, 32, -3.822647662219843e-32, "-0." },
    { "~,0F 3.0483152392039625e-17", 'F', FMT_NONE, 0, FMT_NONE, FMT_NONE, 0, -1, 32, 3.0483152392039625e-17, "0." },
    { "~,1F 392.0", 'F', FMT_NONE, 1, FMT_NONE, FMT_NONE, 0, -1, 32, 392.0, "392.0" },
    { "~,1F 88.869", 'F', FMT_NONE, 1, FMT_NONE, FMT_NONE, 0, -1, 32, 88.869, "88.9" },
    { "~,1F 77.299", 'F', FMT_NONE, 1, FMT_NONE, FMT_NONE, 0, -1, 32, 77.299, "77.3" },
    { "~,1F 83.875", 'F', FMT_NONE, 1, FMT_NONE, FMT_NONE, 0, -1, 32, 83.875, "83.9" },
    { "~,10F 0.12121212121212122", 'F', FMT_NONE, 10, FMT_NONE, FMT_NONE, 0, -1, 32, 0.12121212121212122, "0.1212121212" },
    { "~,10F 3.4291059107488996e8", 'F', FMT_NONE, 10, FMT_NONE, FMT_NONE, 0, -1, 32, 3.4291059107488996e8, "342910591.0748899600" },
    { "~,10F 82.625", 'F', FMT_NONE, 10, FMT_NONE, FMT_NONE, 0, -1, 32, 82.625, "82.6250000000" },
    { "~,10F 0.6071428571428571", 'F', FMT_NONE, 10, FMT_NONE, FMT_NONE, 0, -1, 32, 0.6071428571428571, "0.6071428571" },
    { "~8,3F 61.744", 'F', 8, 3, FMT_NONE, FMT_NONE, 0, -1, 32, 61.744, "  61.744" },
    { "~8,3F 88.858", 'F', 8, 3, FMT_NONE, FMT_NONE, 0, -1, 32, 88.858, "  88.858" },
    { "~8,3F 827.0", 'F', 8, 3, FMT_NONE, FMT_NONE, 0, -1, 32, 827.0, " 827.000" },
    { "~8,3F -2.8022586272995296e-144", 'F', 8, 3, FMT_NONE, FMT_NONE, 0, -1, 32, -2.8022586272995296e-144, "  -0.000" },
    { "~10F -7.028976829779775e-259", 'F', 10, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, -7.028976829779775e-259, "      -0.0" },
    { "~10F 4.749666764882891e-10", 'F', 10, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 4.749666764882891e-10, "       0.0" },
    { "~10F 25.53383145965573", 'F', 10, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 25.53383145965573, "25.5338315" },
    { "~10F 6167.892739041929", 'F', 10, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 6167.892739041929, "6167.89274" },
    { "~4F 94.125", 'F', 4, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 94.125, "94.1" },
    { "~4F 5.974", 'F', 4, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 5.974, "5.97" },
    { "~4F 58.755", 'F', 4, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 58.755, "58.8" },
    { "~4F 71.291", 'F', 4, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 71.291, "71.3" },
    { "~,,2F 1.7291666666666667", 'F', FMT_NONE, FMT_NONE, FMT_NONE, 2, 0, -1, 32, 1.7291666666666667, "172.91666666666667" },
    { "~,,2F 328.0", 'F', FMT_NONE, FMT_NONE, FMT_NONE, 2, 0, -1, 32, 328.0, "32800.0" },
    { "~,,2F 67310.81687818978", 'F', FMT_NONE, FMT_NONE, FMT_NONE, 2, 0, -1, 32, 67310.81687818978, "6731081.687818978" },
    { "~,,2F 243.875", 'F', FMT_NONE, FMT_NONE, FMT_NONE, 2, 0, -1, 32, 243.875, "24387.5" },
    { "~6,2,,'*,'0F 42.88", 'F', 6, 2, FMT_NONE, FMT_NONE, 0, 42, 48, 42.88, "042.88" },
    { "~6,2,,'*,'0F 1.8823529411764706", 'F', 6, 2, FMT_NONE, FMT_NONE, 0, 42, 48, 1.8823529411764706, "001.88" },
    { "~6,2,,'*,'0F 22.75", 'F', 6, 2, FMT_NONE, FMT_NONE, 0, 42, 48, 22.75, "022.75" },
    { "~6,2,,'*,'0F 640.0", 'F', 6, 2, FMT_NONE, FMT_NONE, 0, 42, 48, 640.0, "640.00" },
    { "~,2@F 9.5698194320264e-9", 'F', FMT_NONE, 2, FMT_NONE, FMT_NONE, 1, -1, 32, 9.5698194320264e-9, "+0.00" },
    { "~,2@F 12.5", 'F', FMT_NONE, 2, FMT_NONE, FMT_NONE, 1, -1, 32, 12.5, "+12.50" },
    { "~,2@F 3.3846153846153846", 'F', FMT_NONE, 2, FMT_NONE, FMT_NONE, 1, -1, 32, 3.3846153846153846, "+3.38" },
    { "~,2@F -7.747857022217037e-195", 'F', FMT_NONE, 2, FMT_NONE, FMT_NONE, 1, -1, 32, -7.747857022217037e-195, "-0.00" },
    { "~E 226.25", 'E', FMT_NONE, FMT_NONE, FMT_NONE, 1, 0, -1, 32, 226.25, "2.2625e+2" },
    { "~E 57.473", 'E', FMT_NONE, FMT_NONE, FMT_NONE, 1, 0, -1, 32, 57.473, "5.7473e+1" },
    { "~E -9.350229422095429e256", 'E', FMT_NONE, FMT_NONE, FMT_NONE, 1, 0, -1, 32, -9.350229422095429e256, "-9.35022942209543e+256" },
    { "~E 6.25", 'E', FMT_NONE, FMT_NONE, FMT_NONE, 1, 0, -1, 32, 6.25, "6.25e+0" },
    { "~,3E 6.625", 'E', FMT_NONE, 3, FMT_NONE, 1, 0, -1, 32, 6.625, "6.625e+0" },
    { "~,3E 45.256", 'E', FMT_NONE, 3, FMT_NONE, 1, 0, -1, 32, 45.256, "4.526e+1" },
    { "~,3E -4.193807796204054e185", 'E', FMT_NONE, 3, FMT_NONE, 1, 0, -1, 32, -4.193807796204054e185, "-4.194e+185" },
    { "~,3E 1.8461538461538463", 'E', FMT_NONE, 3, FMT_NONE, 1, 0, -1, 32, 1.8461538461538463, "1.846e+0" },
    { "~10,3E 3.327705219337753e11", 'E', 10, 3, FMT_NONE, 1, 0, -1, 32, 3.327705219337753e11, " 3.328e+11" },
    { "~10,3E 579.0", 'E', 10, 3, FMT_NONE, 1, 0, -1, 32, 579.0, "  5.790e+2" },
    { "~10,3E 1.1881091308460202e-11", 'E', 10, 3, FMT_NONE, 1, 0, -1, 32, 1.1881091308460202e-11, " 1.188e-11" },
    { "~10,3E 5.838709225283127e18", 'E', 10, 3, FMT_NONE, 1, 0, -1, 32, 5.838709225283127e18, " 5.839e+18" },
    { "~,2,2E -1.4687585165563477e65", 'E', FMT_NONE, 2, 2, 1, 0, -1, 32, -1.4687585165563477e65, "-1.47e+65" },
    { "~,2,2E -3.3073002265149753e-158", 'E', FMT_NONE, 2, 2, 1, 0, -1, 32, -3.3073002265149753e-158, "-3.31e-158" },
    { "~,2,2E 70.64", 'E', FMT_NONE, 2, 2, 1, 0, -1, 32, 70.64, "7.06e+01" },
    { "~,2,2E 6.875104832788641e17", 'E', FMT_NONE, 2, 2, 1, 0, -1, 32, 6.875104832788641e17, "6.88e+17" },
    { "~,4,,2E -9.732603835078033e-86", 'E', FMT_NONE, 4, FMT_NONE, 2, 0, -1, 32, -9.732603835078033e-86, "-97.326e-87" },
    { "~,4,,2E -6.532366337423894e238", 'E', FMT_NONE, 4, FMT_NONE, 2, 0, -1, 32, -6.532366337423894e238, "-65.324e+237" },
    { "~,4,,2E 3.4705882352941178", 'E', FMT_NONE, 4, FMT_NONE, 2, 0, -1, 32, 3.4705882352941178, "34.706e-1" },
    { "~,4,,2E -2.3388830062641053e-194", 'E', FMT_NONE, 4, FMT_NONE, 2, 0, -1, 32, -2.3388830062641053e-194, "-23.389e-195" },
    { "~,4,,0E 226.875", 'E', FMT_NONE, 4, FMT_NONE, 0, 0, -1, 32, 226.875, "0.2269e+3" },
    { "~,4,,0E 319.0", 'E', FMT_NONE, 4, FMT_NONE, 0, 0, -1, 32, 319.0, "0.3190e+3" },
    { "~,4,,0E 10.125", 'E', FMT_NONE, 4, FMT_NONE, 0, 0, -1, 32, 10.125, "0.1012e+2" },
    { "~,4,,0E -8.86067859701622e-259", 'E', FMT_NONE, 4, FMT_NONE, 0, 0, -1, 32, -8.86067859701622e-259, "-0.8861e-258" },
    { "~,4,,-2E 202.75", 'E', FMT_NONE, 4, FMT_NONE, -2, 0, -1, 32, 202.75, "0.0020e+5" },
    { "~,4,,-2E 374.0", 'E', FMT_NONE, 4, FMT_NONE, -2, 0, -1, 32, 374.0, "0.0037e+5" },
    { "~,4,,-2E 519.0", 'E', FMT_NONE, 4, FMT_NONE, -2, 0, -1, 32, 519.0, "0.0052e+5" },
    { "~,4,,-2E 63.625", 'E', FMT_NONE, 4, FMT_NONE, -2, 0, -1, 32, 63.625, "0.0064e+4" },
    { "~7,2,1,,'*E 604.0", 'E', 7, 2, 1, 1, 0, 42, 32, 604.0, "6.04e+2" },
    { "~7,2,1,,'*E 3.834719404560629e10", 'E', 7, 2, 1, 1, 0, 42, 32, 3.834719404560629e10, "*******" },
    { "~7,2,1,,'*E -7.028976829779775e-259", 'E', 7, 2, 1, 1, 0, 42, 32, -7.028976829779775e-259, "*******" },
    { "~7,2,1,,'*E 4.946958933685623e-8", 'E', 7, 2, 1, 1, 0, 42, 32, 4.946958933685623e-8, "4.95e-8" },
    { "~G 94.598", 'G', FMT_NONE, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 94.598, "94.598    " },
    { "~G 7.44096462757523e-12", 'G', FMT_NONE, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 7.44096462757523e-12, "7.44096462757523100000000000e-12" },
    { "~G -4.617407537943368e-13", 'G', FMT_NONE, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, -4.617407537943368e-13, "-4.6174075379433680000000000000e-13" },
    { "~G 3.7862052838019736e16", 'G', FMT_NONE, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 3.7862052838019736e16, "37862052838019740.    " },
    { "~,3G 2.169", 'G', FMT_NONE, 3, FMT_NONE, FMT_NONE, 0, -1, 32, 2.169, "2.17    " },
    { "~,3G -4.566630595298482e286", 'G', FMT_NONE, 3, FMT_NONE, FMT_NONE, 0, -1, 32, -4.566630595298482e286, "-4.567e+286" },
    { "~,3G 3.606", 'G', FMT_NONE, 3, FMT_NONE, FMT_NONE, 0, -1, 32, 3.606, "3.61    " },
    { "~,3G 4.5031089601291385e15", 'G', FMT_NONE, 3, FMT_NONE, FMT_NONE, 0, -1, 32, 4.5031089601291385e15, "4.503e+15" },
    { "~12G 4.076923076923077", 'G', 12, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 4.076923076923077, "4.076923076923077    " },
    { "~12G 2.7765435950047724e-14", 'G', 12, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 2.7765435950047724e-14, "2.776543595004772300000000000000e-14" },
    { "~12G 237.125", 'G', 12, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 237.125, " 237.125    " },
    { "~12G 151.125", 'G', 12, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, 32, 151.125, " 151.125    " },
    { "~12,4G 140.0", 'G', 12, 4, FMT_NONE, FMT_NONE, 0, -1, 32, 140.0, "   140.0    " },
    { "~12,4G 94.661", 'G', 12, 4, FMT_NONE, FMT_NONE, 0, -1, 32, 94.661, "   94.66    " },
    { "~12,4G 7.597", 'G', 12, 4, FMT_NONE, FMT_NONE, 0, -1, 32, 7.597, "   7.597    " },
    { "~12,4G -1.448557999518729e195", 'G', 12, 4, FMT_NONE, FMT_NONE, 0, -1, 32, -1.448557999518729e195, "-1.4486e+195" },
};

static void run(const Case *c, int single, const char *name, const char *expected)
{
    StrBuf b;
    sb_init(&b);
    if (c->kind == 'F') fmtfloat_fixed(&b, c->x, single, c->w, c->d, c->k, c->ovf, c->pad, c->at);
    else if (c->kind == 'E')
        fmtfloat_exp(&b, c->x, single, c->w, c->d, c->e, c->k, c->ovf, c->pad, -1, c->at);
    else fmtfloat_general(&b, c->x, single, c->w, c->d, c->e, c->k, c->ovf, c->pad, -1, c->at);
    sb_putc(&b, 0);
    CHECK_STR(name, expected, b.data);
    sb_free(&b);
}

int main(void)
{
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) run(&cases[i], 0, cases[i].name, cases[i].expected);
    /* rationals are printed as CL's single-floats: (format nil "~f" 1/3), "~e" of 100 */
    static const Case singles[] = {
        { "~F 1/3 as single", 'F', FMT_NONE, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, ' ', 1.0 / 3, "0.33333334" },
        { "~F 123456789 as single", 'F', FMT_NONE, FMT_NONE, FMT_NONE, FMT_NONE, 0, -1, ' ', 123456789.0, "123456790.0" },
        { "~,2F 2/3 as single", 'F', FMT_NONE, 2, FMT_NONE, FMT_NONE, 0, -1, ' ', 2.0 / 3, "0.67" },
        { "~,3E 100 as single", 'E', FMT_NONE, 3, FMT_NONE, 1, 0, -1, ' ', 100.0, "1.000f+2" },
        { "~E 1 as single", 'E', FMT_NONE, FMT_NONE, FMT_NONE, 1, 0, -1, ' ', 1.0, "1.0f+0" },
    };
    for (size_t i = 0; i < sizeof singles / sizeof singles[0]; i++)
        run(&singles[i], 1, singles[i].name, singles[i].expected);
    return check_status();
}
