//! Exact rational numbers and their serde form (a decimal string `"-3/4"`).

/// An arbitrary-precision rational number.
pub type Rational = num_rational::BigRational;

/// Serde adapter: a [`Rational`] as the string `"p/q"` (or `"p"` when q = 1).
pub mod serde_rational {
    use super::Rational;
    use serde::{de::Error, Deserialize, Deserializer, Serializer};
    use std::str::FromStr;

    /// Serialise as `"p/q"`.
    pub fn serialize<S: Serializer>(q: &Rational, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&q.to_string())
    }

    /// Deserialise from `"p/q"` or `"p"`.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Rational, D::Error> {
        let text = String::deserialize(d)?;
        Rational::from_str(&text)
            .map_err(|e| D::Error::custom(format!("bad rational {text:?}: {e}")))
    }
}
