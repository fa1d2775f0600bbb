// Forward compatibility: the project's painting scene in the MuJoCo 3 WebAssembly module must
// mean what it means in MuJoCo 2.2.2. At logged configurations (from site_pose_dump's CSV) the
// tcp and handle_grip sites agree within 1e-6 m (and 1e-6 in every rotation-matrix entry).
// usage: node mujoco3_compat.mjs SOURCE_DIR TRAJECTORY.csv REFERENCE.csv
import loadMujoco from "@mujoco/mujoco";
import { readFileSync } from "node:fs";

const [src, trajFile, refFile] = process.argv.slice(2);
const fail = (msg) => {
  console.error("mujoco3_compat: " + msg);
  process.exit(1);
};
const csv = (f) => {
  const l = readFileSync(f, "utf8").trim().split("\n");
  return { header: l[0].split(","), rows: l.slice(1).map((r) => r.split(",").map(Number)) };
};
const traj = csv(trajFile), ref = csv(refFile);
const mj = await loadMujoco();
for (const dir of ["/m/models/moca", "/m/models/props", "/m/sim/tasks/painting"]) mj.FS.mkdirTree(dir);
for (const f of ["models/moca/moca.xml", "models/props/sprayer_on_stand.xml", "models/props/sprayer_grasp.xml",
  "sim/tasks/painting/painting_room.xml", "sim/tasks/painting/painting_cell.xml"])
  mj.FS.writeFile("/m/" + f, readFileSync(src + "/" + f, "utf8"));
const model = mj.MjModel.from_xml_path("/m/sim/tasks/painting/painting_cell.xml");
const data = new mj.MjData(model);
const joints = ["base_x", "base_y", "base_yaw", ...[1, 2, 3, 4, 5, 6, 7].map((i) => "panda_joint" + i)];
const cols = ["base_x_m", "base_y_m", "base_yaw_rad", ...[1, 2, 3, 4, 5, 6, 7].map((i) => `q${i}_rad`)];
const adr = joints.map((j) => model.jnt_qposadr[mj.mj_name2id(model, mj.mjtObj.mjOBJ_JOINT.value, j)]);
const col = cols.map((c) => traj.header.indexOf(c));
const sites = ["tcp", "handle_grip"].map((s) => mj.mj_name2id(model, mj.mjtObj.mjOBJ_SITE.value, s));
let worst = 0;
traj.rows.forEach((row, r) => {
  data.qpos.set(model.qpos0);
  adr.forEach((a, j) => (data.qpos[a] = row[col[j]]));
  mj.mj_kinematics(model, data);
  sites.forEach((s, k) => {
    const expect = ref.rows[r].slice(1 + 12 * k, 13 + 12 * k);
    for (let i = 0; i < 3; ++i) worst = Math.max(worst, Math.abs(data.site_xpos[3 * s + i] - expect[i]));
    for (let i = 0; i < 9; ++i) worst = Math.max(worst, Math.abs(data.site_xmat[9 * s + i] - expect[3 + i]));
  });
});
if (!(worst <= 1e-6)) fail(`largest difference ${worst} over ${traj.rows.length} configurations`);
console.log(`ok: MuJoCo ${mj.mj_versionString()} matches 2.2.2 at ${traj.rows.length} configurations (worst ${worst.toExponential(2)})`);
