#pragma once
// A controller: one of the paper's three (equations 4, 5 and 10; see
// controller.hpp) or an expression with evolved free variables
// (controller_expression.hpp). A small value: copies share the parsed
// expression, which is immutable.
#include <memory>

namespace ubot {

enum class ControllerType { Independent, Wave, TwoJointWave, Expression };

class ControllerExpression;

class Controller {
 public:
  // One of the paper's controllers (not Expression: use the other constructor).
  Controller(ControllerType type = ControllerType::Wave);  // NOLINT: implicit, a built-in is a controller
  explicit Controller(std::shared_ptr<const ControllerExpression> expression);

  ControllerType type() const { return type_; }
  bool isExpression() const { return type_ == ControllerType::Expression; }
  // The parsed expression; null unless isExpression().
  const ControllerExpression* expression() const { return expression_.get(); }

  // The same controller: the same type, and for expressions the same text.
  friend bool operator==(const Controller& a, const Controller& b);

 private:
  ControllerType type_;
  std::shared_ptr<const ControllerExpression> expression_;
};

}  // namespace ubot
