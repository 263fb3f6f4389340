//! The one variable table of an FMU: each variable written once, as a row
//! of [`variable_table!`](crate::variable_table), with its metadata and where its value lives.
//!
//! From the rows the macro makes, in one expansion and so in one order:
//!
//! - `vr::NAME`, the value-reference constants;
//! - `VARIABLES`, the [`Variable`](crate::variable::Variable)s of the
//!   model's [`ModelInfo`] (and so of
//!   `modelDescription.xml`, its `min`/`max` and the GUID);
//! - the model's [`Table`] implementation (with `info = NAME;`, the
//!   model's `ModelInfo` static, whose `variables` are `VARIABLES`);
//! - `PLACES`, one [`Place`] per variable: how `fmi2Get/Set*` read and write
//!   it. The layer's default [`Fmi2Model`](crate::Fmi2Model) methods dispatch
//!   through them, and the FMU state stores every parameter in table order
//!   through them ([`crate::fmu_state`]), so no variable can be stored as
//!   another.
//!
//! A row is `NAME = vr: role(arguments);` with one of these roles (`path` is
//! the field path, as written after `p.`, `i.` or `o.`):
//!
//! | role | arguments | value lives in |
//! | --- | --- | --- |
//! | `real_parameter` | name, description, variability, kind, start, path | `m.parameters().path` |
//! | `integer_parameter` | name, description, variability, kind, start, path | the same, an `i32` |
//! | `integer_parameter_via` | name, description, variability, kind, start, to, from, path | the same, converted by `to(x) -> i32` and `from(i32) -> Result<x, impl Display>` |
//! | `enumeration_parameter_via` | name, description, variability, type name, start item, to, from, path | the same, for an Enumeration |
//! | `boolean_parameter` | name, description, variability, start, path | the same, a `bool` |
//! | `input` | name, description, kind, path | the input signal `path` of the model's inputs |
//! | `output` | name, description, kind, path | `m.outputs()?.path` |
//! | `boolean_output` | name, description, path | the same, a `bool` |
//! | `output_of` | method, name, description, kind, path | `m.method()?.path`: outputs that cost less than all of `outputs()` (read off the state, held values) |
//! | `boolean_output_of` | method, name, description, path | the same, a `bool` |
//! | `calculated` | name, description, kind, `fn(&M) -> Result<f64, ModelError>` | computed |
//!
//! The generated closures call these methods of the model, which it defines
//! inherently (the table is the contract): `parameters(&self) -> &P`,
//! `change_parameters(&mut self, impl FnOnce(&mut P)) -> Result<(), ModelError>`
//! (checks the changed set and applies it), `outputs(&self) ->
//! Result<O, ModelError>` (or a reference), and for inputs `inputs(&self) ->
//! &I`, `inputs_mut(&mut self) -> &mut I` and `inputs_changed(&mut self)`
//! (called after a change, e.g. to drop cached outputs), where each input
//! field is a signal with `at(t) -> f64`, `set(value, t)` and
//! `continue_with_derivative(t, order, value)` (the `order`-th derivative at
//! the communication point `t`, `1 <= order <=
//! max_input_derivative_order`), and the time is
//! [`Fmi2Model::time`](crate::Fmi2Model::time).

use crate::model::ModelError;
use crate::variable::ModelInfo;

/// What a model's variable table gives the layer: the description and
/// where each variable lives. [`variable_table!`](crate::variable_table) implements it.
pub trait Table: Sized + 'static {
    /// The one variable table, sorted by value reference.
    fn info() -> &'static ModelInfo;

    /// Where each variable of [`ModelInfo::variables`] lives, in the same
    /// order. Empty for a model that overrides every getter and setter and
    /// its FMU-state codec.
    fn places() -> &'static [Place<Self>] {
        &[]
    }
}

/// A setter of a variable of type `T` of model `M`.
pub type Setter<M, T> = fn(&mut M, T) -> Result<(), ModelError>;

/// How the layer reads and writes one variable of model `M`.
pub enum Place<M> {
    /// A Real parameter, output or calculated parameter (`set` only for
    /// parameters).
    Real {
        get: fn(&M) -> Result<f64, ModelError>,
        set: Option<Setter<M, f64>>,
    },
    /// An Integer (or Enumeration) parameter.
    Integer {
        get: fn(&M) -> i32,
        set: Setter<M, i32>,
    },
    /// A Boolean parameter or output (`set` only for parameters).
    Boolean {
        get: fn(&M) -> Result<bool, ModelError>,
        set: Option<Setter<M, bool>>,
    },
    /// A continuous Real input, extrapolated with the derivatives of
    /// `fmi2SetRealInputDerivatives`.
    Input {
        get: fn(&M) -> f64,
        set: fn(&mut M, f64),
        set_derivative: fn(&mut M, usize, f64),
    },
}

/// The parameter conversion of an `integer_parameter_via` row, as a
/// [`ModelError`] naming the variable.
pub fn converted<T, E: std::fmt::Display>(
    name: &str,
    value: i32,
    result: Result<T, E>,
) -> Result<T, ModelError> {
    result.map_err(|e| ModelError::new(format!("{name} = {value} refused: {e}")))
}

/// Defines `vr`, `VARIABLES` and `PLACES` of a model from one list of rows
/// (see the [module documentation](self)).
#[macro_export]
macro_rules! variable_table {
    (
        model = $model:ty;
        info = $info:ident;
        $( $(#[$doc:meta])* $konst:ident = $vr:literal : $role:ident ( $($args:tt)* ); )*
    ) => {
        /// Value references. Never renumber: other people's system
        /// structures refer to them.
        pub mod vr {
            $( $(#[$doc])* pub const $konst: $crate::variable::ValueReference = $vr; )*
        }

        /// The variables, in table order (sorted by value reference, checked
        /// at instantiation).
        pub static VARIABLES: &[$crate::variable::Variable] = &[
            $( $crate::__table_variable!($vr, $role ( $($args)* )) ),*
        ];

        /// Where each variable of [`VARIABLES`] lives, in the same order.
        pub static PLACES: &[$crate::table::Place<$model>] = &[
            $( $crate::__table_place!($model, $role ( $($args)* )) ),*
        ];

        impl $crate::table::Table for $model {
            fn info() -> &'static $crate::variable::ModelInfo {
                &$info
            }

            fn places() -> &'static [$crate::table::Place<$model>] {
                PLACES
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
#[rustfmt::skip]
macro_rules! __table_variable {
    (@parameter $vr:literal, $name:literal, $desc:literal, $kind:expr, $var:ident, $start:expr) => {
        $crate::variable::Variable::parameter($vr, $name, $desc, $kind, $crate::variable::Variability::$var, $start)
    };
    ($vr:literal, real_parameter($name:literal, $desc:literal, $var:ident, $kind:expr, $start:expr, $($path:tt)+)) => {
        $crate::__table_variable!(@parameter $vr, $name, $desc, $kind, $var, $crate::variable::Start::Real($start))
    };
    ($vr:literal, integer_parameter($name:literal, $desc:literal, $var:ident, $kind:expr, $start:expr, $($path:tt)+)) => {
        $crate::__table_variable!(@parameter $vr, $name, $desc, $kind, $var, $crate::variable::Start::Integer($start))
    };
    ($vr:literal, integer_parameter_via($name:literal, $desc:literal, $var:ident, $kind:expr, $start:expr, $to:path, $from:path, $($path:tt)+)) => {
        $crate::__table_variable!(@parameter $vr, $name, $desc, $kind, $var, $crate::variable::Start::Integer($start))
    };
    ($vr:literal, enumeration_parameter_via($name:literal, $desc:literal, $var:ident, $type_name:literal, $start:expr, $to:path, $from:path, $($path:tt)+)) => {
        $crate::__table_variable!(@parameter $vr, $name, $desc, $crate::variable::Kind::Enumeration { type_name: $type_name }, $var, $crate::variable::Start::Enumeration($start))
    };
    ($vr:literal, boolean_parameter($name:literal, $desc:literal, $var:ident, $start:expr, $($path:tt)+)) => {
        $crate::__table_variable!(@parameter $vr, $name, $desc, $crate::variable::Kind::Boolean, $var, $crate::variable::Start::Boolean($start))
    };
    ($vr:literal, input($name:literal, $desc:literal, $kind:expr, $($path:tt)+)) => {
        $crate::variable::Variable::real_input($vr, $name, $desc, $kind)
    };
    ($vr:literal, output($name:literal, $desc:literal, $kind:expr, $($path:tt)+)) => {
        $crate::variable::Variable::output($vr, $name, $desc, $kind)
    };
    ($vr:literal, boolean_output($name:literal, $desc:literal, $($path:tt)+)) => {
        $crate::variable::Variable::discrete_output($vr, $name, $desc, $crate::variable::Kind::Boolean)
    };
    ($vr:literal, output_of($method:ident, $name:literal, $desc:literal, $kind:expr, $($path:tt)+)) => {
        $crate::__table_variable!($vr, output($name, $desc, $kind, $($path)+))
    };
    ($vr:literal, boolean_output_of($method:ident, $name:literal, $desc:literal, $($path:tt)+)) => {
        $crate::__table_variable!($vr, boolean_output($name, $desc, $($path)+))
    };
    ($vr:literal, calculated($name:literal, $desc:literal, $kind:expr, $get:expr)) => {
        $crate::variable::Variable::calculated($vr, $name, $desc, $kind)
    };
}

#[doc(hidden)]
#[macro_export]
#[rustfmt::skip]
macro_rules! __table_place {
    (@parameter $model:ty, $Variant:ident, $T:ty, $($path:tt)+) => {
        $crate::table::Place::$Variant {
            get: |m: &$model| Ok(m.parameters().$($path)+),
            set: Some(|m: &mut $model, v: $T| m.change_parameters(|p| p.$($path)+ = v)),
        }
    };
    (@output_of $model:ty, $Variant:ident, $method:ident, $($path:tt)+) => {
        $crate::table::Place::$Variant { get: |m: &$model| Ok(m.$method()?.$($path)+), set: None }
    };
    ($model:ty, real_parameter($name:literal, $desc:literal, $var:ident, $kind:expr, $start:expr, $($path:tt)+)) => {
        $crate::__table_place!(@parameter $model, Real, f64, $($path)+)
    };
    ($model:ty, boolean_parameter($name:literal, $desc:literal, $var:ident, $start:expr, $($path:tt)+)) => {
        $crate::__table_place!(@parameter $model, Boolean, bool, $($path)+)
    };
    ($model:ty, integer_parameter($name:literal, $desc:literal, $var:ident, $kind:expr, $start:expr, $($path:tt)+)) => {
        $crate::table::Place::Integer {
            get: |m: &$model| m.parameters().$($path)+,
            set: |m: &mut $model, v: i32| m.change_parameters(|p| p.$($path)+ = v),
        }
    };
    ($model:ty, integer_parameter_via($name:literal, $desc:literal, $var:ident, $kind:expr, $start:expr, $to:path, $from:path, $($path:tt)+)) => {
        $crate::table::Place::Integer {
            get: |m: &$model| $to(m.parameters().$($path)+),
            set: |m: &mut $model, v: i32| {
                let x = $crate::table::converted($name, v, $from(v))?;
                m.change_parameters(|p| p.$($path)+ = x)
            },
        }
    };
    ($model:ty, enumeration_parameter_via($name:literal, $desc:literal, $var:ident, $type_name:literal, $start:expr, $to:path, $from:path, $($path:tt)+)) => {
        $crate::__table_place!($model, integer_parameter_via($name, $desc, $var, (), $start, $to, $from, $($path)+))
    };
    ($model:ty, input($name:literal, $desc:literal, $kind:expr, $($path:tt)+)) => {
        $crate::table::Place::Input {
            get: |m: &$model| m.inputs().$($path)+.at($crate::Fmi2Model::time(m)),
            set: |m: &mut $model, v: f64| {
                let t = $crate::Fmi2Model::time(m);
                m.inputs_mut().$($path)+.set(v, t);
                m.inputs_changed();
            },
            set_derivative: |m: &mut $model, order: usize, v: f64| {
                let t = $crate::Fmi2Model::time(m);
                m.inputs_mut().$($path)+.continue_with_derivative(t, order, v);
                m.inputs_changed();
            },
        }
    };
    ($model:ty, output($name:literal, $desc:literal, $kind:expr, $($path:tt)+)) => {
        $crate::__table_place!(@output_of $model, Real, outputs, $($path)+)
    };
    ($model:ty, boolean_output($name:literal, $desc:literal, $($path:tt)+)) => {
        $crate::__table_place!(@output_of $model, Boolean, outputs, $($path)+)
    };
    ($model:ty, output_of($method:ident, $name:literal, $desc:literal, $kind:expr, $($path:tt)+)) => {
        $crate::__table_place!(@output_of $model, Real, $method, $($path)+)
    };
    ($model:ty, boolean_output_of($method:ident, $name:literal, $desc:literal, $($path:tt)+)) => {
        $crate::__table_place!(@output_of $model, Boolean, $method, $($path)+)
    };
    ($model:ty, calculated($name:literal, $desc:literal, $kind:expr, $get:expr)) => {
        $crate::table::Place::Real { get: $get, set: None }
    };
}
