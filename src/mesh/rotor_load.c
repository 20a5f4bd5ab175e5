/* rotor_load.c: sq_mesh_rotor_config: [disc] and [material] (model module), [mesh] and [hat],
 * starting from sq_mesh_rotor_defaults, with the hat's geometry checked so that the swept
 * section cannot intersect itself. */
#include <math.h>
#include <string.h>

#include "mesh_impl.h"

static void report_cfg(void *user, const char *section, const char *key, const char *msg)
{
    sq_config_problem(user, section, key, "%s", msg);
}

void sq_mesh_rotor_defaults(sq_mesh_rotor *model)
{
    memset(model, 0, sizeof *model);
    sq_mesh_defaults(&model->mesh);
    model->hat.enabled = 0;
    model->hat.clamp = SQ_HAT_CLAMP_BOLT_CIRCLE;
}

void sq_mesh_rotor_config(sq_config *cfg, sq_mesh_rotor *model)
{
    sq_mesh_rotor_defaults(model);
    sq_disc_load(cfg, &model->disc);
    sq_mesh_options *o = &model->mesh;
    sq_config_accept_section(cfg, "mesh");
    sq_config_int(cfg, "mesh", "radial_elements", &o->radial_elements, 0, o->radial_elements,
                  1, 10000);
    sq_config_int(cfg, "mesh", "circumferential_elements", &o->circumferential_elements, 0,
                  o->circumferential_elements, 3, 100000);
    sq_config_int(cfg, "mesh", "thickness_elements", &o->thickness_elements, 0,
                  o->thickness_elements, 1, 1000);
    sq_config_int(cfg, "mesh", "order", &o->order, 0, o->order, 1, 2);
    sq_hat *h = &model->hat;
    h->enabled = sq_config_has_section(cfg, "hat");
    if (h->enabled) {
        sq_config_real(cfg, "hat", "wall_thickness", &h->wall_thickness, SQ_POSITIVE("m"));
        sq_config_real(cfg, "hat", "height", &h->height, SQ_POSITIVE("m"));
        sq_config_real(cfg, "hat", "flange_thickness", &h->flange_thickness, SQ_POSITIVE("m"));
        sq_config_real(cfg, "hat", "bore_radius", &h->bore_radius, SQ_POSITIVE("m"));
        sq_config_real(cfg, "hat", "bolt_circle_radius", &h->bolt_circle_radius, SQ_POSITIVE("m"));
        int clamp = (int)h->clamp;
        sq_config_choice(cfg, "hat", "clamp", &clamp, 0, clamp, sq_hat_clamp_names);
        h->clamp = (sq_hat_clamp)clamp;
    }
    /* Cross-key checks only on values that passed their own range checks. */
    if (sq_config_problem_count(cfg) == 0)
        sq_mesh_rotor_problems(model, report_cfg, cfg);
}
