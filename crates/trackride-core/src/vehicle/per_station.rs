//! Stations and per-station values. A vehicle has n road-wheel stations per side,
//! 2 ≤ n ≤ 12, numbered front to rear and ordered left 1..n then right 1..n (MODEL.md §9).
//! A per-station value in a vehicle file is one value for every station, a list of n (front to
//! rear) for both sides, or `{ left = [...n], right = [...n] }`.

use crate::error::SpecError;
use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Serialize, Serializer};
use std::fmt;
use std::marker::PhantomData;

/// Fewest stations per side.
pub const MIN_PER_SIDE: usize = 2;
/// Most stations per side.
pub const MAX_PER_SIDE: usize = 12;
/// Most stations of a vehicle (both sides).
pub const MAX_STATIONS: usize = 2 * MAX_PER_SIDE;

/// Vehicle side of a station.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    Left,
    Right,
}

/// A station as users name it: side and 1-based number front to rear ("L3").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct StationId {
    pub side: Side,
    /// 1 (front) ..= n (rear).
    pub number: usize,
}

impl fmt::Display for StationId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self.side {
            Side::Left => 'L',
            Side::Right => 'R',
        };
        write!(f, "{s}{}", self.number)
    }
}

/// How many stations a vehicle has, and how station indices map to names: index k in
/// 0..n is left k+1, index n + k is right k+1 (MODEL.md §9).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Layout {
    per_side: usize,
}

impl Layout {
    /// `per_side` stations on each side; 2..=12.
    pub fn new(per_side: usize) -> Result<Layout, SpecError> {
        if (MIN_PER_SIDE..=MAX_PER_SIDE).contains(&per_side) {
            Ok(Layout { per_side })
        } else {
            Err(SpecError::new(
                "stations.count",
                format!(
                    "a vehicle has {MIN_PER_SIDE} to {MAX_PER_SIDE} stations per side, got {per_side}"
                ),
            ))
        }
    }

    /// The paper's tank: 7 stations per side.
    pub const PAPER: Layout = Layout { per_side: 7 };

    pub fn per_side(self) -> usize {
        self.per_side
    }

    /// Stations of the vehicle (both sides).
    pub fn count(self) -> usize {
        2 * self.per_side
    }

    /// Degrees of freedom of the model, 3 + 2n.
    pub fn dof(self) -> usize {
        3 + self.count()
    }

    /// The station at index `k` (0..count).
    pub fn id(self, k: usize) -> StationId {
        let side = if k < self.per_side {
            Side::Left
        } else {
            Side::Right
        };
        StationId {
            side,
            number: k % self.per_side + 1,
        }
    }

    /// Every station, in index order.
    pub fn ids(self) -> impl Iterator<Item = StationId> {
        (0..self.count()).map(move |k| self.id(k))
    }

    /// The index of a station, if the vehicle has it.
    pub fn index(self, id: StationId) -> Option<usize> {
        if id.number == 0 || id.number > self.per_side {
            return None;
        }
        let base = match id.side {
            Side::Left => 0,
            Side::Right => self.per_side,
        };
        Some(base + id.number - 1)
    }

    /// A station named as users write it ("L3", "r1"), if the vehicle has it.
    pub fn parse(self, name: &str) -> Option<usize> {
        let mut chars = name.trim().chars();
        let side = match chars.next()?.to_ascii_uppercase() {
            'L' => Side::Left,
            'R' => Side::Right,
            _ => return None,
        };
        let number: usize = chars.as_str().parse().ok()?;
        self.index(StationId { side, number })
    }
}

/// A per-station value as written in a vehicle file, before the station count is known.
#[derive(Clone, Debug, PartialEq)]
pub enum PerStation<T> {
    /// One value for every station.
    Uniform(T),
    /// Front to rear, the same on both sides.
    BothSides(Vec<T>),
    /// Front to rear, per side.
    Sides { left: Vec<T>, right: Vec<T> },
}

impl<T: Clone> PerStation<T> {
    pub fn uniform(x: T) -> Self {
        PerStation::Uniform(x)
    }

    /// The same values, front to rear, on both sides.
    pub fn both_sides(v: impl Into<Vec<T>>) -> Self {
        PerStation::BothSides(v.into())
    }

    /// One value per station in index order (left 1..n, right 1..n).
    pub fn from_stations(values: &[T]) -> Self
    where
        T: PartialEq,
    {
        let n = values.len() / 2;
        let (left, right) = values.split_at(n);
        if values.iter().all(|x| *x == values[0]) {
            PerStation::Uniform(values[0].clone())
        } else if left == right {
            PerStation::BothSides(left.to_vec())
        } else {
            PerStation::Sides {
                left: left.to_vec(),
                right: right.to_vec(),
            }
        }
    }

    /// The number of stations per side this value implies, if it is a list. `Err` when the
    /// two sides' lists differ in length.
    pub fn per_side(&self) -> Result<Option<usize>, String> {
        match self {
            PerStation::Uniform(_) => Ok(None),
            PerStation::BothSides(v) => Ok(Some(v.len())),
            PerStation::Sides { left, right } if left.len() == right.len() => Ok(Some(left.len())),
            PerStation::Sides { left, right } => Err(format!(
                "`left` has {} values but `right` has {}",
                left.len(),
                right.len()
            )),
        }
    }

    /// One value per station of `layout`, in index order; `key` names the value in errors.
    pub fn resolve(&self, layout: Layout, key: &str) -> Result<Vec<T>, SpecError> {
        let n = layout.per_side();
        let wrong = |what: &str, got: usize| {
            SpecError::new(
                key,
                format!(
                    "{what} has {got} values; the vehicle has {n} stations per side, so {n} are expected (front to rear)"
                ),
            )
        };
        match self {
            PerStation::Uniform(x) => Ok(vec![x.clone(); layout.count()]),
            PerStation::BothSides(v) if v.len() == n => Ok(v.iter().chain(v).cloned().collect()),
            PerStation::BothSides(v) => Err(wrong("the list", v.len())),
            PerStation::Sides { left, .. } if left.len() != n => Err(wrong("`left`", left.len())),
            PerStation::Sides { right, .. } if right.len() != n => {
                Err(wrong("`right`", right.len()))
            }
            PerStation::Sides { left, right } => Ok(left.iter().chain(right).cloned().collect()),
        }
    }
}

impl<T: Serialize> Serialize for PerStation<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        match self {
            PerStation::Uniform(x) => x.serialize(s),
            PerStation::BothSides(v) => v.serialize(s),
            PerStation::Sides { left, right } => {
                let mut m = s.serialize_map(Some(2))?;
                m.serialize_entry("left", left)?;
                m.serialize_entry("right", right)?;
                m.end()
            }
        }
    }
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for PerStation<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(PerStationVisitor(PhantomData))
    }
}

struct PerStationVisitor<T>(PhantomData<T>);

impl<T> PerStationVisitor<T> {
    fn scalar<'de, E: de::Error>(v: impl de::IntoDeserializer<'de, E>) -> Result<PerStation<T>, E>
    where
        T: Deserialize<'de>,
    {
        T::deserialize(v.into_deserializer()).map(PerStation::Uniform)
    }
}

impl<'de, T: Deserialize<'de>> Visitor<'de> for PerStationVisitor<T> {
    type Value = PerStation<T>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(
            "one value for every station, a list of n values (front to rear, both sides), or { left = [n values], right = [n values] }",
        )
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
        Self::scalar(v)
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
        Self::scalar(v)
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
        Self::scalar(v)
    }
    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Self::Value, E> {
        Self::scalar(v)
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
        Self::scalar(v.to_string())
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut v = Vec::new();
        while let Some(x) = seq.next_element::<T>()? {
            if v.len() >= MAX_PER_SIDE {
                return Err(de::Error::custom(format!(
                    "the list has more than {MAX_PER_SIDE} values; a side has at most {MAX_PER_SIDE} stations"
                )));
            }
            v.push(x);
        }
        Ok(PerStation::BothSides(v))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
        let (mut left, mut right): (Option<Vec<T>>, Option<Vec<T>>) = (None, None);
        while let Some(key) = map.next_key::<String>()? {
            let slot = match key.as_str() {
                "left" => &mut left,
                "right" => &mut right,
                other => return Err(de::Error::unknown_field(other, &["left", "right"])),
            };
            if slot.is_some() {
                return Err(de::Error::custom(format!("`{key}` is given twice")));
            }
            let v: Vec<T> = map.next_value()?;
            if v.len() > MAX_PER_SIDE {
                return Err(de::Error::custom(format!(
                    "`{key}` has {} values; a side has at most {MAX_PER_SIDE} stations",
                    v.len()
                )));
            }
            *slot = Some(v);
        }
        let left = left.ok_or_else(|| de::Error::missing_field("left"))?;
        let right = right.ok_or_else(|| de::Error::missing_field("right"))?;
        Ok(PerStation::Sides { left, right })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_and_names_round_trip_for_every_station_count() {
        for n in MIN_PER_SIDE..=MAX_PER_SIDE {
            let layout = Layout::new(n).unwrap();
            assert_eq!(layout.count(), 2 * n);
            for (k, id) in layout.ids().enumerate() {
                assert_eq!(layout.index(id), Some(k));
                assert_eq!(layout.parse(&id.to_string()), Some(k));
            }
            assert_eq!(layout.id(0).to_string(), "L1");
            assert_eq!(layout.id(2 * n - 1).to_string(), format!("R{n}"));
            assert_eq!(layout.parse(&format!("L{}", n + 1)), None);
        }
        assert!(Layout::new(1).is_err() && Layout::new(13).is_err());
        assert_eq!(Layout::PAPER.parse("x3"), None);
        assert_eq!(Layout::PAPER.parse("L0"), None);
    }

    #[derive(Deserialize)]
    struct File {
        v: PerStation<f64>,
    }

    fn parse(text: &str) -> Result<PerStation<f64>, String> {
        toml::from_str::<File>(text)
            .map(|f| f.v)
            .map_err(|e| e.to_string())
    }

    #[test]
    fn the_three_forms_resolve_to_one_value_per_station() {
        let layout = Layout::new(3).unwrap();
        let resolve = |t: &str| parse(t).unwrap().resolve(layout, "v").unwrap();
        assert_eq!(resolve("v = 2"), vec![2.0; 6]);
        assert_eq!(resolve("v = [1, 2, 3]"), vec![1.0, 2.0, 3.0, 1.0, 2.0, 3.0]);
        assert_eq!(
            resolve("v = { left = [1, 2, 3], right = [4, 5, 6.5] }"),
            vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.5]
        );
    }

    #[test]
    fn a_list_of_the_wrong_length_names_the_key_and_the_expected_length() {
        let layout = Layout::new(5).unwrap();
        let e = parse("v = [1, 2, 3]")
            .unwrap()
            .resolve(layout, "stations.arm_length_m")
            .unwrap_err();
        assert_eq!(e.key, "stations.arm_length_m");
        assert!(e.reason.contains("3 values") && e.reason.contains("5 are expected"));
        let sides = parse("v = { left = [1, 2], right = [1, 2, 3] }").unwrap();
        assert!(sides.per_side().unwrap_err().contains("`right` has 3"));
        assert!(parse("v = [1,2,3,4,5,6,7,8,9,10,11,12,13]").is_err());
        assert!(parse("v = { left = [1], up = [2] }").is_err());
    }

    #[test]
    fn compact_forms_are_chosen_when_serialising() {
        let same = PerStation::from_stations(&[1.0; 4]);
        assert_eq!(same, PerStation::Uniform(1.0));
        let sym = PerStation::from_stations(&[1.0, 2.0, 1.0, 2.0]);
        assert_eq!(sym, PerStation::BothSides(vec![1.0, 2.0]));
        let asym = PerStation::from_stations(&[1.0, 2.0, 3.0, 2.0]);
        assert!(matches!(asym, PerStation::Sides { .. }));
    }
}
