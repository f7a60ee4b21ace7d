/* A C program built against an installed sgrl, by pkg-config and by find_package
 * (tests/plugin/install.cmake): one NPC crosses the level. Usage: client level.nav */
#include <sgrl/sgrl.h>
#include <stdio.h>

int main(int argc, char** argv) {
  sgrl_world* world = NULL;
  sgrl_agent_def def;
  sgrl_agent_id npc;
  sgrl_agent_state state;
  int frame;
  if (argc != 2 || sgrl_abi_version() != SGRL_ABI_VERSION) return 2;
  if (sgrl_world_create(argv[1], &world) != SGRL_OK || sgrl_agent_def_default(&def) != SGRL_OK) {
    fprintf(stderr, "error: %s\n", sgrl_last_error());
    return 1;
  }
  def.x = 3.5;
  def.y = 3.5;
  if (sgrl_agent_add(world, &def, &npc) != SGRL_OK || sgrl_agent_set_goal(world, npc, 46.5, 46.5) != SGRL_OK) {
    fprintf(stderr, "error: %s\n", sgrl_last_error());
    return 1;
  }
  for (frame = 0; frame < 60 * 300; ++frame) {
    if (sgrl_world_step(world, 1.0 / 60.0) != SGRL_OK || sgrl_agent_get_state(world, npc, &state) != SGRL_OK) break;
    if (state.status == SGRL_AGENT_ARRIVED) {
      printf("sgrl %s: arrived at (%.2f, %.2f)\n", sgrl_version(), state.x, state.y);
      sgrl_world_destroy(world);
      return 0;
    }
  }
  sgrl_world_destroy(world);
  fprintf(stderr, "error: the NPC did not arrive\n");
  return 1;
}
