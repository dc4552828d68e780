"""The step functions release the GIL: plants stepped in two Python threads at once give the same
results as one after the other, and so do two runs."""

import threading

import numpy as np

import uvms


def step_plant(seed: int, steps: int) -> np.ndarray:
    m = uvms.Model.default()
    s = uvms.State(m)
    s.phi = np.deg2rad([0, -100, 100, 0, 100, -100])
    plant = uvms.Plant(m, s, seed=seed)
    rng = np.random.default_rng(seed)
    plant.set_voltages(rng.uniform(-4, 4, m.nthrusters))
    plant.set_velocity_commands(rng.uniform(-0.2, 0.2, m.njoints))
    for _ in range(steps):
        plant.step(0.005)
    x = plant.state
    return np.concatenate([x.r0, x.q0, x.phi, x.zeta])


def test_two_threads_step_two_plants_as_one_after_the_other():
    sequential = [step_plant(1, 400), step_plant(2, 400)]
    out = [None, None]

    def work(i):
        out[i] = step_plant(i + 1, 400)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    np.testing.assert_array_equal(out[0], sequential[0])
    np.testing.assert_array_equal(out[1], sequential[1])
    assert not np.array_equal(out[0], out[1])


def test_two_runs_in_threads():
    scenarios = [uvms.load_scenario("case1", {"duration": 2, "seed": s}) for s in (1, 2)]
    sequential = [uvms.run(sc).array.copy() for sc in scenarios]
    out = [None, None]

    def work(i):
        out[i] = uvms.run(scenarios[i]).array.copy()

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i in range(2):
        np.testing.assert_array_equal(out[i], sequential[i])
