"""Learning by counting: hand-computed counts, smoothing, ProbCog's tables, the default model."""
from __future__ import annotations

import numpy as np
import pytest

from app.probcog.database import Database
from app.probcog.errors import DatabaseError
from app.probcog.format import read_model
from app.probcog.learn import learn, structure
from app.probcog.service import DEFAULT_MODEL, MODELS_DIR, load_observations, relearn
from tests.probcog.conftest import TINY, meals_file


@pytest.fixture(scope="module")
def tiny_train():
    return Database.from_file(TINY / "train.blogdb")


def test_counts_equal_hand_counts(tiny, tiny_train):
    model = learn(structure(tiny), tiny_train)
    part = model.fragments_for("takesPartIn")[0].table
    assert part[0] == (1.0, 0.0)  # Ann takes part in M1, M2, M3
    assert np.allclose(part[1], (1 / 3, 2 / 3))  # Bob only in M1 (closed world: absent = False)
    sits = model.fragments_for("sitsAtIn")[0].table  # rows: (name, seat, takesPartIn)
    assert np.allclose(sits[0], (2 / 3, 1 / 3))  # Ann at SeatA in M1, M2, not M3
    assert np.allclose(sits[2], (1 / 3, 2 / 3))  # Ann at SeatB only in M3
    assert sits[1] == (0.5, 0.5) and sits[3] == (0.5, 0.5)  # Ann never absent: unseen -> uniform
    assert sits[4] == (0.0, 1.0) and sits[6] == (1.0, 0.0)  # Bob at SeatB in M1
    assert sits[5] == (0.0, 1.0) and sits[7] == (0.0, 1.0)  # Bob absent in M2, M3: no seat
    food = model.fragments_for("consumesAnyIn")[0].table  # (name, food)
    assert np.allclose(food[0], (2 / 3, 1 / 3)) and food[1] == (0.0, 1.0)
    uses = model.fragments_for("usesAnyForIn")[0].table  # (consumed, utensil, food)
    assert uses[0] == (0.5, 0.5)  # Ann had tea in M1 (mug) and M2 (no mug listed: False)
    assert uses[3] == (1.0, 0.0) and uses[1] == (0.0, 1.0)  # Bob's soup: a bowl, no mug
    assert uses[4] == (0.0, 1.0)  # never a utensil for what one does not consume
    assert all(not np.isnan(x) for f in model.fragments for row in f.table for x in row)


def test_dirichlet_and_bdeu_smoothing(tiny, tiny_train):
    dirichlet = learn(tiny, tiny_train, prior="dirichlet", pseudo_count=1.0)
    part = dirichlet.fragments_for("takesPartIn")[0].table
    assert np.allclose(part[0], (4 / 5, 1 / 5)) and np.allclose(part[1], (2 / 5, 3 / 5))
    bdeu = learn(tiny, tiny_train, prior="bdeu", equivalent_sample_size=4.0)  # +1 per cell: 2 rows x 2
    assert np.allclose(bdeu.fragments_for("takesPartIn")[0].table[1], (2 / 5, 3 / 5))
    assert bdeu.fragments_for("sitsAtIn")[0].table[1] == (0.5, 0.5)


def test_bad_training_value_is_reported(tiny):
    with pytest.raises(DatabaseError, match="Carl"):
        learn(tiny, Database.from_strings(["name(Pa)=Carl"]))


def test_learning_probcog_train_reproduces_the_xml_tables(meals):
    db = Database.from_file(meals_file("train.blogdb"))
    learned = learn(structure(meals), db)
    for given, ours in zip(meals.fragments, learned.fragments):
        assert np.allclose(given.table, ours.table, atol=1e-12), given.child


def test_shipped_default_model_is_the_model_learned_from_the_shipped_observations():
    spec = read_model(MODELS_DIR / "table_setting.spec.yaml")
    learned = relearn(spec, load_observations())
    shipped = read_model(DEFAULT_MODEL)
    for a, b in zip(learned.fragments, shipped.fragments):
        assert np.allclose(a.table, b.table, atol=1e-6), a.child


def test_relearn_from_rows_as_the_service_stores_them(default_model):
    rows = [(a.predicate, a.args, a.value) for a in load_observations().atoms]
    db = Database.from_dict(Database.from_rows(rows).to_dict())
    assert relearn(default_model, db).fragments_for("sitsAtIn")[0].table == \
        relearn(structure(default_model), load_observations()).fragments_for("sitsAtIn")[0].table


def test_preconditions_select_the_fragment_when_grounding_and_learning():
    from app.probcog.format import read_model as read
    from app.probcog.service import query
    model = read(TINY.parent / "guests.yaml")
    ev = ["mealT(M)=Dinner", "isGuest(G)", "takesPartIn(H,M)=False"]
    r = query(model, ev, ["takesPartIn(G,M)", "takesPartIn(X,M)"])
    assert r.results["takesPartIn(G,M)"] == pytest.approx(0.6) and r.results["takesPartIn(X,M)"] == pytest.approx(0.8)
    db = Database.from_strings(["isGuest(G1)", "isGuest(G2)", "mealT(M1)=Dinner", "mealT(M2)=Dinner",
                                "takesPartIn(G1,M1)", "takesPartIn(H1,M1)", "takesPartIn(H1,M2)",
                                "mealT(M3)=Breakfast", "takesPartIn(H1,M3)"])
    learned = learn(structure(model), db)
    host, guest = learned.fragments_for("takesPartIn")
    assert host.table == ((1.0, 0.0), (1.0, 0.0))  # H1 at every meal
    assert np.allclose(guest.table[1], (0.25, 0.75))  # two guests, two dinners: one visit
    assert guest.table[0] == (0.0, 1.0)  # no guest at breakfast


def test_counting_agrees_with_pgmpys_estimator_on_the_groundings(tiny, tiny_train):
    """pgmpy's DiscreteMLE on one row per grounding of sitsAtIn is an independent oracle."""
    import itertools
    import warnings

    import pandas as pd
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FutureWarning)
        from pgmpy.models import DiscreteBayesianNetwork
        from pgmpy.parameter_estimator import DiscreteMLE
    facts = tiny_train.as_map()
    names = {"Pa": "Ann", "Pb": "Bob"}
    rows = [{"name": names[p], "pl": s, "tp": facts.get(("takesPartIn", (p, m)), "False"),
             "sits": facts.get(("sitsAtIn", (p, s, m)), "False")}
            for p, m, s in itertools.product(names, ["M1", "M2", "M3"], ["SeatA", "SeatB"])]
    net = DiscreteBayesianNetwork([("name", "sits"), ("pl", "sits"), ("tp", "sits")])
    states = {"name": ["Ann", "Bob"], "pl": ["SeatA", "SeatB"], "tp": ["True", "False"], "sits": ["True", "False"]}
    fitted = DiscreteMLE(state_names=states).fit(net, pd.DataFrame(rows))
    cpd = next(c for c in fitted.parameters_ if c.variable == "sits")
    assert cpd.variables == ["sits", "name", "pl", "tp"]  # pgmpy sorts parents: the fragment's order here
    ours = np.array(learn(structure(tiny), tiny_train).fragments_for("sitsAtIn")[0].table)
    assert np.allclose(ours.T, cpd.get_values())
