//! The last gate before output: every number a command is about to print must be finite.
//! serde_json would print a NaN or an infinity as `null` and a table as `NaN`/`inf` — a
//! silent wrong number. [`check`] walks any `Serialize` report and returns a typed error
//! naming the first non-finite field (its path, e.g. `joints[2].gradient[5]`).

use serde::ser::{self, Serialize};

use super::common::CliError;

/// `Ok` if every `f32`/`f64` in `value` is finite; else [`CliError::NonFiniteOutput`]
/// naming the field.
///
/// ```ignore
/// assert!(check(&vec![1.0, 2.0]).is_ok());
/// assert!(check(&vec![1.0, f64::NAN]).is_err());
/// ```
pub fn check<T: Serialize + ?Sized>(value: &T) -> Result<(), CliError> {
    let mut walker = Walker { path: Vec::new(), bad: None };
    // The walker's own errors only stop the walk early; the finding is in `bad`.
    let _ = value.serialize(&mut walker);
    match walker.bad {
        None => Ok(()),
        Some((field, value)) => Err(CliError::NonFiniteOutput { field, value }),
    }
}

struct Walker {
    path: Vec<String>,
    bad: Option<(String, f64)>,
}

#[derive(Debug)]
struct NonFiniteFound;

impl std::fmt::Display for NonFiniteFound {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("non-finite number")
    }
}

impl std::error::Error for NonFiniteFound {}

impl ser::Error for NonFiniteFound {
    fn custom<T: std::fmt::Display>(_: T) -> Self {
        NonFiniteFound
    }
}

impl Walker {
    fn float(&mut self, v: f64) -> Result<(), NonFiniteFound> {
        if v.is_finite() {
            return Ok(());
        }
        let field = self.path.concat();
        self.bad = Some((if field.is_empty() { "(value)".into() } else { field }, v));
        Err(NonFiniteFound)
    }
    fn nested<T: Serialize + ?Sized>(&mut self, segment: String, value: &T) -> Result<(), NonFiniteFound> {
        self.path.push(segment);
        let r = value.serialize(&mut *self);
        self.path.pop();
        r
    }
}

type R = Result<(), NonFiniteFound>;

/// A compound (sequence, map, struct, variant) being walked; `index` counts elements.
struct Compound<'a> {
    walker: &'a mut Walker,
    index: usize,
}

impl<'a> ser::Serializer for &'a mut Walker {
    type Ok = ();
    type Error = NonFiniteFound;
    type SerializeSeq = Compound<'a>;
    type SerializeTuple = Compound<'a>;
    type SerializeTupleStruct = Compound<'a>;
    type SerializeTupleVariant = Compound<'a>;
    type SerializeMap = Compound<'a>;
    type SerializeStruct = Compound<'a>;
    type SerializeStructVariant = Compound<'a>;

    fn serialize_bool(self, _: bool) -> R {
        Ok(())
    }
    fn serialize_i8(self, _: i8) -> R {
        Ok(())
    }
    fn serialize_i16(self, _: i16) -> R {
        Ok(())
    }
    fn serialize_i32(self, _: i32) -> R {
        Ok(())
    }
    fn serialize_i64(self, _: i64) -> R {
        Ok(())
    }
    fn serialize_u8(self, _: u8) -> R {
        Ok(())
    }
    fn serialize_u16(self, _: u16) -> R {
        Ok(())
    }
    fn serialize_u32(self, _: u32) -> R {
        Ok(())
    }
    fn serialize_u64(self, _: u64) -> R {
        Ok(())
    }
    fn serialize_f32(self, v: f32) -> R {
        self.float(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> R {
        self.float(v)
    }
    fn serialize_char(self, _: char) -> R {
        Ok(())
    }
    fn serialize_str(self, _: &str) -> R {
        Ok(())
    }
    fn serialize_bytes(self, _: &[u8]) -> R {
        Ok(())
    }
    fn serialize_none(self) -> R {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> R {
        value.serialize(self)
    }
    fn serialize_unit(self) -> R {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> R {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> R {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _: &'static str, value: &T) -> R {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        value: &T,
    ) -> R {
        self.nested(format!(".{variant}"), value)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Compound<'a>, NonFiniteFound> {
        Ok(Compound { walker: self, index: 0 })
    }
    fn serialize_tuple(self, _: usize) -> Result<Compound<'a>, NonFiniteFound> {
        Ok(Compound { walker: self, index: 0 })
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Compound<'a>, NonFiniteFound> {
        Ok(Compound { walker: self, index: 0 })
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Compound<'a>, NonFiniteFound> {
        Ok(Compound { walker: self, index: 0 })
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Compound<'a>, NonFiniteFound> {
        Ok(Compound { walker: self, index: 0 })
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Compound<'a>, NonFiniteFound> {
        Ok(Compound { walker: self, index: 0 })
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Compound<'a>, NonFiniteFound> {
        Ok(Compound { walker: self, index: 0 })
    }
}

impl Compound<'_> {
    fn element<T: Serialize + ?Sized>(&mut self, value: &T) -> R {
        let i = self.index;
        self.index += 1;
        self.walker.nested(format!("[{i}]"), value)
    }
    fn field<T: Serialize + ?Sized>(&mut self, key: &'static str, value: &T) -> R {
        let dot = if self.walker.path.is_empty() { "" } else { "." };
        self.walker.nested(format!("{dot}{key}"), value)
    }
}

macro_rules! sequence {
    ($trait:ident, $method:ident) => {
        impl ser::$trait for Compound<'_> {
            type Ok = ();
            type Error = NonFiniteFound;
            fn $method<T: Serialize + ?Sized>(&mut self, value: &T) -> R {
                self.element(value)
            }
            fn end(self) -> R {
                Ok(())
            }
        }
    };
}

sequence!(SerializeSeq, serialize_element);
sequence!(SerializeTuple, serialize_element);
sequence!(SerializeTupleStruct, serialize_field);
sequence!(SerializeTupleVariant, serialize_field);

impl ser::SerializeMap for Compound<'_> {
    type Ok = ();
    type Error = NonFiniteFound;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, _: &T) -> R {
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> R {
        self.element(value)
    }
    fn end(self) -> R {
        Ok(())
    }
}

impl ser::SerializeStruct for Compound<'_> {
    type Ok = ();
    type Error = NonFiniteFound;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, value: &T) -> R {
        self.field(key, value)
    }
    fn end(self) -> R {
        Ok(())
    }
}

impl ser::SerializeStructVariant for Compound<'_> {
    type Ok = ();
    type Error = NonFiniteFound;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, value: &T) -> R {
        self.field(key, value)
    }
    fn end(self) -> R {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::check;
    use serde::Serialize;

    #[derive(Serialize)]
    struct Joint {
        value: f64,
        gradient: Vec<f64>,
    }

    #[derive(Serialize)]
    struct Report {
        name: String,
        worst: Option<f64>,
        joints: Vec<Joint>,
    }

    #[test]
    fn finite_reports_pass_and_the_first_non_finite_field_is_named() {
        let good = Report {
            name: "x".into(),
            worst: None,
            joints: vec![Joint { value: 1.0, gradient: vec![0.0, 2.0] }],
        };
        assert!(check(&good).is_ok());
        let bad = Report {
            name: "x".into(),
            worst: Some(1.0),
            joints: vec![
                Joint { value: 1.0, gradient: vec![0.0] },
                Joint { value: 2.0, gradient: vec![0.0, f64::INFINITY] },
            ],
        };
        let e = check(&bad).unwrap_err().to_string();
        assert!(e.contains("joints[1].gradient[1]") && e.contains("inf"), "{e}");
        let e = check(&Report { name: "x".into(), worst: Some(f64::NAN), joints: vec![] })
            .unwrap_err()
            .to_string();
        assert!(e.contains("worst") && e.contains("NaN"), "{e}");
    }
}
